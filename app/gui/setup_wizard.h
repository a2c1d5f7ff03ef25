#pragma once
// The calibration wizard (QWizard): one page per set-up procedure (widgets/wizard/), wired to the
// SetupController -- page intents become session calls, session models become page contents, entering a page
// starts its engine activity, leaving it forwards stores the step's result. The pages never compute.
// calibration.json is written when the summary page is reached, into <exportDir>/<subject>-<time>/.
//
// Threading: GUI thread only, every method.

#include "app/gui/setup_controller.h"

#include "widgets/wizard/intro_pages.h"
#include "widgets/wizard/pose_page.h"
#include "widgets/wizard/shoulder_page.h"
#include "widgets/wizard/teach_in_page.h"
#include "widgets/wizard/threshold_page.h"

#include <QWizard>

namespace reachstim::gui {

class SetupWizard : public QWizard {
  Q_OBJECT
 public:
  enum PageId { kPreflight, kThresholds, kPoses, kShoulder, kTeachIn, kSummary };

  // GUI thread. `exportDir`: where the set-up's folder with calibration.json is created.
  SetupWizard(SetupController& session, const QString& exportDir, QWidget* parent = nullptr);

  // GUI thread. Pages, for the main window and tests.
  wizard::ThresholdPage* thresholdPage() const { return thresholds_; }
  wizard::PosePage* posePage() const { return poses_; }
  wizard::ShoulderPage* shoulderPage() const { return shoulder_; }
  wizard::TeachInPage* teachInPage() const { return teachIn_; }
  wizard::SummaryPage* summaryPage() const { return summary_; }
  // GUI thread. Where calibration.json went ("" until stored).
  QString storedPath() const { return storedPath_; }
  // GUI thread. Starts again from the preflight page.
  void restartSetup();

 protected:
  void accept() override;
  void reject() override;

 private:
  void onPageChanged(int id);

  SetupController& session_;
  QString exportDir_;
  QString storedPath_;
  wizard::PreflightPage* preflight_ = nullptr;
  wizard::ThresholdPage* thresholds_ = nullptr;
  wizard::PosePage* poses_ = nullptr;
  wizard::ShoulderPage* shoulder_ = nullptr;
  wizard::TeachInPage* teachIn_ = nullptr;
  wizard::SummaryPage* summary_ = nullptr;
};

}  // namespace reachstim::gui
