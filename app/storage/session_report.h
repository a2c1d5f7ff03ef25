#pragma once
// What the PDF session report says, as plain text sections: patient and session, the calibration
// summary, the trials table and one movements table per trial. Computed here (Qt Core) so that tests
// check the content and the PDF writer only lays it out.

#include "app/storage/session_export.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace reachstim::storage {

struct ReportSection {
  QString heading;
  QStringList lines;        // "label: value" lines before the table
  QStringList tableHeader;  // empty: no table
  std::vector<QStringList> tableRows;
};

// Any thread; not RT-safe. Errors in cm, durations in s, as the paper's Tables 2-4 give them.
std::vector<ReportSection> sessionReportSections(const SessionReport& report);

// Any thread; not RT-safe. "ReachStim session <date>, patient <code>".
QString sessionReportTitle(const SessionReport& report);

}  // namespace reachstim::storage
