#pragma once
// How many sessions of a patient came before a date: the training the virtual patient has had when a
// session of that date starts (sim::sessionSubject). One count for the GUI's session dialog and
// `reachstim-cli trial --patient --date`.
//
// Threads: the store's (Qt SQL connections belong to the thread that opened them); not real-time safe.

#include "app/storage/trial_store.h"
#include "engine/common/result.h"

#include <QDate>
#include <QString>

namespace reachstim::storage {

// Sessions of the patient with `code` dated before `date`; 0 for a code the store does not know yet.
Result<int> sessionsBefore(TrialStore& store, const QString& code, const QDate& date);

}  // namespace reachstim::storage
