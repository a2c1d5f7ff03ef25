// The calibration wizard driven by clicks on its real buttons completes on the virtual patient (fast mode,
// 5x real time, the therapist's hands simulated; at 20x a loaded machine's click latency became seconds of
// bedside time and failed the onset and pose checks) and stores its results: the SetupResult the trials use
// and calibration.json, which reads back to the same values.
#include "app/backends/simulated_backends.h"
#include "app/bedside/files/calibration_json.h"
#include "app/bedside/simulated_setup.h"
#include "app/gui/bedside_controller.h"
#include "app/gui/setup_controller.h"
#include "app/gui/setup_wizard.h"
#include "tests/support/simulated_bedside.h"
#include "widgets/wizard/intro_pages.h"
#include "widgets/wizard/pose_page.h"
#include "widgets/wizard/shoulder_page.h"
#include "widgets/wizard/teach_in_page.h"
#include "widgets/wizard/threshold_page.h"

#include <QAbstractButton>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

using namespace reachstim;
using namespace reachstim::gui;
using namespace reachstim::wizard;

namespace {

constexpr int kWaitMs = 20000;

// Waits until the button can be pressed, then presses it as the therapist would.
bool press(QAbstractButton* button) {
  if (!button || !QTest::qWaitFor([&] { return button->isEnabled() && button->isVisible(); }, kWaitMs)) {
    return false;
  }
  QTest::mouseClick(button, Qt::LeftButton);
  return true;
}

QPushButton* named(QWidget* page, const char* name) {
  return page->findChild<QPushButton*>(name);
}

}  // namespace

class TstSetupWizard : public QObject {
  Q_OBJECT

  bool next(SetupWizard& wizard, int expectedId) {
    return press(wizard.button(QWizard::NextButton)) &&
           QTest::qWaitFor([&] { return wizard.currentId() == expectedId; }, kWaitMs);
  }

 private slots:
  void wizardCompletesOnTheVirtualPatient() {
    QTemporaryDir out;
    BedsideOptions options;
    options.mode = settings::RunMode::Fast;
    options.fast_factor = 5.0;  // a 100 ms late click is 0.5 s of ramp at the bedside
    BedsideController controller(support::simulatedFor(options), options);
    QVERIFY(controller.ok());
    SetupController session(controller);
    SetupWizard wizard(session, out.path());
    wizard.resize(1000, 760);
    wizard.show();
    QVERIFY(QTest::qWaitForWindowExposed(&wizard));
    QCOMPARE(wizard.currentId(), int(SetupWizard::kPreflight));
    QVERIFY(next(wizard, SetupWizard::kThresholds));

    // Thresholds: place, ramp, "motion visible" once the joint moved 2 deg, "maximum" when the patient says
    // so.
    ThresholdPage* thresholds = wizard.thresholdPage();
    for (Muscle m : kThresholdOrder) {
      QCOMPARE(thresholds->selectedMuscle(), static_cast<int>(index(m)));
      QVERIFY(press(named(thresholds, "placeButton")));
      QVERIFY(press(named(thresholds, "startButton")));
      QVERIFY2(QTest::qWaitFor(
                   [&] { return thresholds->model().rampingMuscle == static_cast<int>(index(m)); }, kWaitMs),
               qPrintable(QString("hands %1 pending %2 latched %3")
                              .arg(int(thresholds->model().hands))
                              .arg(thresholds->model().pending)
                              .arg(thresholds->model().latched)));
      QVERIFY(QTest::qWaitFor(
          [&] {
            const auto& model = thresholds->model();
            return model.contractionVisible || model.moved_deg > 2.0 || model.patientSaysMax;
          },
          kWaitMs));
      if (!thresholds->model().patientSaysMax) {
        QVERIFY(press(named(thresholds, "visibleButton")));
      }
      // The patient's limit, the search limit, or the ramp's own end where the muscle slips its
      // locked brake (then the maximum is set and marked, nothing to press).
      QVERIFY(QTest::qWaitFor(
          [&] {
            const auto& model = thresholds->model();
            return model.patientSaysMax || model.atSearchLimit || model.rampingMuscle < 0;
          },
          60000));
      if (thresholds->model().rampingMuscle >= 0) {
        QVERIFY(press(named(thresholds, "maximumButton")));
      }
      QVERIFY(QTest::qWaitFor([&] { return thresholds->model().rampingMuscle < 0; }, kWaitMs));
    }
    QVERIFY(thresholds->model().complete);
    QVERIFY(next(wizard, SetupWizard::kPoses));

    // 12 poses: move there (the hands let go; they hold a pose the brakes could not hold resting), record;
    // redo a pose whose recording failed.
    PosePage* poses = wizard.posePage();
    QVERIFY(QTest::qWaitFor([&] { return poses->model().poses.size() == 12; }, kWaitMs));
    for (int i = 0; i < 12; ++i) {
      QCOMPARE(poses->selectedPose(), i);
      // A resting pose fails when its 25 samples spread over 1.15 deg (pose_calibration_procedure.h); a still
      // arm's encoder noise alone spreads 1.2 deg at times, and an arm still settling in its shells 1.4 deg
      // (S1's third pose): re-recorded, it passes once settled, after a varying number of attempts when the
      // machine is loaded.
      for (int attempt = 0; attempt < 6; ++attempt) {
        const Hands placed = poses->model().poses[i].handHeld ? Hands::Holding : Hands::Off;
        QVERIFY(press(named(poses, "guideButton")));
        QVERIFY(QTest::qWaitFor([&] { return !poses->model().pending && poses->model().hands == placed; },
                                kWaitMs));
        QVERIFY(press(named(poses, "recordButton")));
        QVERIFY(QTest::qWaitFor(
            [&] {
              const auto s = poses->model().poses[i].state;
              return poses->model().recording < 0 &&
                     (s == PoseRow::State::Recorded || s == PoseRow::State::Failed);
            },
            kWaitMs));
        if (poses->model().poses[i].state == PoseRow::State::Recorded) {
          break;
        }
        poses->selectPose(i);
      }
      QCOMPARE(poses->model().poses[i].state, PoseRow::State::Recorded);
    }
    QVERIFY(QTest::qWaitFor([&] { return poses->model().hasFit; }, kWaitMs));
    // The paper's 0.4-1.8 cm (Table 2). With the therapist carrying the arm during the poses
    // (VIRTUAL_PATIENT.md 4.2) S1 measured 0.396-0.40 cm here; with the poses resting in the shells (ours,
    // pose_calibration_procedure.h) 1.12 cm, as the headless set-up's 1.15 cm.
    QVERIFY2(poses->model().rms_m >= 0.009 && poses->model().rms_m < 0.014,
             qPrintable(QString::number(poses->model().rms_m)));
    QVERIFY(next(wizard, SetupWizard::kShoulder));

    // Shoulder: rest pose, step response, identified model and design, accept.
    ShoulderPage* shoulder = wizard.shoulderPage();
    QVERIFY(press(named(shoulder, "placeButton")));
    QVERIFY(press(named(shoulder, "recordButton")));
    QVERIFY(QTest::qWaitFor(
        [&] { return shoulder->model().identified || !shoulder->model().error.isEmpty(); }, kWaitMs));
    QVERIFY2(shoulder->model().identified, qPrintable(shoulder->model().error));
    QVERIFY(shoulder->model().simulated_deg.size() == shoulder->model().measured_deg.size());
    QVERIFY(press(named(shoulder, "acceptButton")));
    QVERIFY(next(wizard, SetupWizard::kTeachIn));

    // Teach-in: mouth, then rest.
    TeachInPage* teach = wizard.teachInPage();
    for (const char* pose : {"mouth", "rest"}) {
      const int which = QString(pose) == "mouth" ? TeachInPage::kMouth : TeachInPage::kRest;
      QVERIFY(press(named(teach, qPrintable(QString("guide_%1").arg(pose)))));
      QVERIFY(press(named(teach, qPrintable(QString("teach_%1").arg(pose)))));
      QVERIFY(
          QTest::qWaitFor([&] { return teach->model().taught[static_cast<std::size_t>(which)]; }, kWaitMs));
    }
    QVERIFY(next(wizard, SetupWizard::kSummary));

    // Stored: the result and calibration.json agree, and they describe this subject.
    QVERIFY(session.complete());
    QVERIFY(!wizard.storedPath().isEmpty());
    auto reread = bedside::readCalibrationFile(wizard.storedPath());
    QVERIFY2(reread.ok(), reread.ok() ? "" : reread.error().c_str());
    const bedside::SetupResult& result = session.result();
    for (Muscle m : kAllMuscles) {
      QCOMPARE(muscle(reread->stimulation, m).max_uC, muscle(result.stimulation, m).max_uC);
      QVERIFY(muscle(result.stimulation, m).max_uC > 0.0);
    }
    // The onsets agree with the headless bedside procedure's on the same subject (which sees the
    // contraction in the same tick): the GUI's only extra is the therapist's reaction through the queues.
    sim::SubjectParams subject = *sim::subjectPreset(options.subject.toStdString());
    subject.seed = options.seed;
    auto bedsidePatient = sim::VirtualPatient::create(subject);
    QVERIFY(bedsidePatient.ok());
    auto bedside = bedside::runSimulatedSetup(backends::simulatedBackends(**bedsidePatient));
    QVERIFY(bedside.ok());
    for (Muscle m : kAllMuscles) {
      const double gui = muscle(result.stimulation, m).threshold_uC;
      const double headless = muscle(bedside->stimulation, m).threshold_uC;
      QVERIFY2(gui >= headless - 0.1 && gui <= headless + 0.8,
               qPrintable(QString("%1: onset %2 uC in the wizard, %3 uC at the headless bedside")
                              .arg(QString::fromUtf8(name(m).data(), static_cast<qsizetype>(name(m).size())))
                              .arg(gui)
                              .arg(headless)));
    }
    const auto& dm = muscle(result.stimulation, Muscle::DeltoidMedial);
    QVERIFY(dm.threshold_uC > 0.0 && dm.threshold_uC < dm.max_uC);
    // Lengths within 7 mm as the headless calibration (devices/sim/README.md; measured here: 3.0 mm at most).
    QVERIFY(std::abs(result.kinematics.params.arm.l_u - sim::subjectPreset("S1")->upper_arm_length_m) <
            0.007);
    QVERIFY(std::abs(result.kinematics.params.arm.l_f - sim::subjectPreset("S1")->forearm_length_m) < 0.007);
    QCOMPARE(result.poses.size(), std::size_t(12));
    // Shoulder fit ~99 % with a delay of 4-7 samples (devices/sim/README.md, app/gui/README.md; measured
    // 98.8-99.2 %, delay 5-6).
    QVERIFY2(result.shoulder.fit.fit_percent > 95.0,
             qPrintable(QString::number(result.shoulder.fit.fit_percent)));
    QVERIFY(result.shoulder.fit.model.delay >= 4 && result.shoulder.fit.model.delay <= 7);
    QCOMPARE(reread->mouth, result.mouth);
    // About two minutes at the bedside as in the paper (README: 128-155 s headless; this script measured
    // 137.3-138.7 s in 9 runs beside two busy loops on 2 cores).
    QVERIFY2(result.duration_s > 120.0 && result.duration_s < 170.0,
             qPrintable(QString::number(result.duration_s)));

    QSignalSpy finished(&session, &SetupController::finished);
    QVERIFY(press(wizard.button(QWizard::FinishButton)));
    QCOMPARE(finished.count(), 1);
    qInfo(
        "set-up: %.1f s at the bedside (simulated), %.1f s wall clock in the fast mode; RMS %.3f cm, "
        "l_u %.1f mm off, l_f %.1f mm off, shoulder fit %.1f %%, delay %d",
        result.duration_s, session.wallSeconds(), result.kinematics.rms_m * 100,
        (result.kinematics.params.arm.l_u - sim::subjectPreset("S1")->upper_arm_length_m) * 1e3,
        (result.kinematics.params.arm.l_f - sim::subjectPreset("S1")->forearm_length_m) * 1e3,
        result.shoulder.fit.fit_percent, result.shoulder.fit.model.delay);
  }
};

QTEST_MAIN(TstSetupWizard)
#include "tst_setup_wizard.moc"
