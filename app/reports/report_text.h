#pragma once
// The translation context of every text in the PDF reports (session report, progress over sessions):
// ReportText::tr("..."), which lupdate finds. Qt Core only.

#include <QCoreApplication>

namespace reachstim::reports {

class ReportText {
  Q_DECLARE_TR_FUNCTIONS(reachstim::reports::ReportText)
};

}  // namespace reachstim::reports
