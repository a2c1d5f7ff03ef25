#include "app/gui/setup_wizard.h"

#include "widgets/wizard/intro_pages.h"
#include "widgets/wizard/pose_page.h"
#include "widgets/wizard/shoulder_page.h"
#include "widgets/wizard/teach_in_page.h"
#include "widgets/wizard/threshold_page.h"

#include <QDateTime>
#include <QDir>

namespace reachstim::gui {

SetupWizard::SetupWizard(SetupController& session, const QString& exportDir, QWidget* parent)
    : QWizard(parent), session_(session), exportDir_(exportDir) {
  setObjectName("setupWizard");
  setWindowTitle(tr("Set-up"));
  setWizardStyle(QWizard::ClassicStyle);
  setOption(QWizard::NoBackButtonOnStartPage);
  setOption(QWizard::NoBackButtonOnLastPage);
  preflight_ = new wizard::PreflightPage(this);
  thresholds_ = new wizard::ThresholdPage(this);
  poses_ = new wizard::PosePage(this);
  shoulder_ = new wizard::ShoulderPage(this);
  teachIn_ = new wizard::TeachInPage(this);
  summary_ = new wizard::SummaryPage(this);
  setPage(kPreflight, preflight_);
  setPage(kThresholds, thresholds_);
  setPage(kPoses, poses_);
  setPage(kShoulder, shoulder_);
  setPage(kTeachIn, teachIn_);
  setPage(kSummary, summary_);

  using wizard::PosePage, wizard::ShoulderPage, wizard::TeachInPage, wizard::ThresholdPage;
  connect(thresholds_, &ThresholdPage::placeArmRequested, &session_, &SetupController::placeArmForMuscle);
  connect(thresholds_, &ThresholdPage::startRequested, &session_, &SetupController::startRamp);
  connect(thresholds_, &ThresholdPage::motionVisibleRequested, &session_, &SetupController::motionVisible);
  connect(thresholds_, &ThresholdPage::maximumToleratedRequested, &session_,
          &SetupController::maximumTolerated);
  connect(thresholds_, &ThresholdPage::stopRequested, &session_, &SetupController::stopRamp);
  connect(thresholds_, &ThresholdPage::acceptRequested, &session_, &SetupController::acceptThresholds);
  connect(poses_, &PosePage::guideRequested, &session_, &SetupController::guideToPose);
  connect(poses_, &PosePage::recordRequested, &session_, &SetupController::recordPose);
  connect(poses_, &PosePage::placementBrakesRequested, &session_, &SetupController::placementBrakes);
  connect(poses_, &PosePage::acceptRequested, &session_, &SetupController::acceptPoses);
  connect(shoulder_, &ShoulderPage::placeArmRequested, &session_, &SetupController::placeArmForStep);
  connect(shoulder_, &ShoulderPage::recordRequested, &session_, &SetupController::startStep);
  connect(shoulder_, &ShoulderPage::stopRequested, &session_, &SetupController::stopStep);
  connect(shoulder_, &ShoulderPage::acceptRequestedByTherapist, &session_, &SetupController::acceptShoulder);
  connect(teachIn_, &TeachInPage::guideRequested, &session_, &SetupController::guideToTeachPose);
  connect(teachIn_, &TeachInPage::teachRequested, &session_, &SetupController::teach);
  connect(teachIn_, &TeachInPage::placementBrakesRequested, &session_, &SetupController::placementBrakes);
  connect(teachIn_, &TeachInPage::acceptRequested, &session_, &SetupController::acceptTeachIn);

  connect(&session_, &SetupController::thresholdsChanged, thresholds_, &ThresholdPage::setModel);
  connect(&session_, &SetupController::posesChanged, poses_, &PosePage::setModel);
  connect(&session_, &SetupController::shoulderChanged, shoulder_, &ShoulderPage::setModel);
  connect(&session_, &SetupController::teachInChanged, teachIn_, &TeachInPage::setModel);
  connect(&session_, &SetupController::stimulatingChanged, this, [this](bool on) {
    for (int id : pageIds()) {
      static_cast<wizard::SetupPage*>(page(id))->setStimulating(on);
    }
  });
  for (int id : pageIds()) {
    // The simulated hands' buttons only where the backend has them (hardware: the therapist's hands).
    static_cast<wizard::SetupPage*>(page(id))->setSimulatedHands(session_.simulatedHands());
  }
  connect(this, &QWizard::currentIdChanged, this, &SetupWizard::onPageChanged);
  preflight_->setModel(session_.preflight());
}

void SetupWizard::restartSetup() {
  storedPath_.clear();
  preflight_->setModel(session_.preflight());
  restart();
}

void SetupWizard::onPageChanged(int id) {
  switch (id) {
    case kPreflight:
      // Nothing is started here: the brakes are locked from power-up or by the activity still running
      // (the hold after an earlier set-up), so opening the wizard leaves the patient untouched.
      preflight_->setModel(session_.preflight());
      break;
    case kThresholds:
      session_.enterThresholds();
      break;
    case kPoses:
      session_.enterPoses();
      break;
    case kShoulder:
      session_.enterStepResponse();
      break;
    case kTeachIn:
      session_.enterTeachIn();
      break;
    case kSummary: {
      session_.hold();
      const QString folder =
          QDir(exportDir_)
              .filePath(QString("setup-%1").arg(QDateTime::currentDateTime().toString("yyyyMMdd-hhmmss")));
      auto stored = session_.store(folder);
      wizard::SummaryModel model = session_.summary();
      if (stored) {
        storedPath_ = *stored;
        model.storedPath = storedPath_;
      } else {
        model.error = tr("calibration.json was not written: %1").arg(QString::fromStdString(stored.error()));
      }
      summary_->setModel(model);
      break;
    }
    default:
      break;
  }
}

void SetupWizard::accept() {
  session_.finish();
  QWizard::accept();
}

void SetupWizard::reject() {
  session_.hold();
  QWizard::reject();
}

}  // namespace reachstim::gui
