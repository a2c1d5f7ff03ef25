// "Release brakes for placement" on the pose page when the backend has no simulated hands (a real
// exoskeleton): the virtual patient's devices minus the hands stand in for the hardware. The real page's
// button releases the brakes through the supervised step (the exoskeleton reports them released, nothing
// is stimulated), pressing it again locks them, they lock by themselves after the time-out, and an
// emergency stop locks them in the first tick after the press and keeps them locked after the reset.
// A pose is recorded with the brakes locked again, as with the simulated hands.
#include "app/bedside/placement_brakes.h"
#include "app/gui/setup_controller.h"
#include "app/gui/setup_wizard.h"
#include "engine/setup/pose_calibration_procedure.h"
#include "tests/support/simulated_bedside.h"

#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>

using namespace reachstim;
using namespace reachstim::gui;

namespace {

bool allLocked(const BrakeArray& b) {
  return b[0] && b[1] && b[2];
}
bool noneLocked(const BrakeArray& b) {
  return !b[0] && !b[1] && !b[2];
}
bool nothingStimulated(const TelemetryRecord& r) {
  for (double q : r.charge_uC) {
    if (q != 0.0) {
      return false;
    }
  }
  return true;
}

}  // namespace

class TstPlacementBrakes : public QObject {
  Q_OBJECT

  struct Bench {
    QTemporaryDir dir;
    BedsideController controller;
    SetupController session{controller};
    SetupWizard wizard{session, dir.path()};

    static bedside::Backends withoutHands(const BedsideOptions& options) {
      bedside::Backends b = support::simulatedFor(options);
      b.hands = nullptr;  // the therapist's own hands, as on hardware
      return b;
    }
    explicit Bench(const BedsideOptions& options, bool hands = false)
        : controller(hands ? support::simulatedFor(options) : withoutHands(options), options) {
      session.enterPoses();
    }
    const bedside::ActivityLog& log() { return controller.current()->log(); }
    const bedside::ActivityStatus& status() { return log().status; }
    QPushButton* button() { return wizard.posePage()->findChild<QPushButton*>("releaseBrakesButton"); }
    QPushButton* guide() { return wizard.posePage()->findChild<QPushButton*>("guideButton"); }
  };

  static BedsideOptions fast() {
    BedsideOptions options;
    options.mode = settings::RunMode::Fast;
    options.fast_factor = 10.0;
    return options;
  }

 private slots:
  void theButtonReleasesAndLocksTheBrakes() {
    Bench b(fast());
    QVERIFY2(b.controller.ok(), qPrintable(b.controller.error()));
    QVERIFY(!b.session.simulatedHands());
    QVERIFY(b.button() && b.guide());
    QVERIFY(b.button()->isVisibleTo(b.wizard.posePage()));
    QVERIFY(b.guide()->isHidden());  // no simulated hands to move the arm
    QVERIFY(
        QTest::qWaitFor([&] { return b.log().hasStatus && allLocked(b.status().brakes_reported); }, 10000));
    QVERIFY(b.button()->isEnabled());

    b.button()->click();
    QVERIFY(QTest::qWaitFor([&] { return noneLocked(b.status().brakes_reported); }, 10000));
    QVERIFY(b.status().placement_released);
    QVERIFY(b.status().placement_remaining_s > 0.0);
    QVERIFY(b.button()->isChecked());
    const std::size_t released = b.log().telemetry.size();
    QVERIFY(QTest::qWaitFor([&] { return b.log().telemetry.size() > released + 10; }, 10000));
    for (std::size_t i = released; i < b.log().telemetry.size(); ++i) {
      QVERIFY(noneLocked(b.log().telemetry[i].brakes_locked));
      QVERIFY(nothingStimulated(b.log().telemetry[i]));
    }

    b.button()->click();
    QVERIFY(QTest::qWaitFor([&] { return allLocked(b.status().brakes_reported); }, 10000));
    QVERIFY(!b.status().placement_released);
    QVERIFY(!b.status().placement_timed_out);
    QVERIFY(!b.button()->isChecked());
    QVERIFY(!b.status().latched);

    // The pose is recorded as with the simulated hands, the arm now held by the brakes.
    const int pose = b.wizard.posePage()->selectedPose();
    b.wizard.posePage()->findChild<QPushButton*>("recordButton")->click();
    QVERIFY(QTest::qWaitFor(
        [&] {
          return b.status().poses.poses[static_cast<std::size_t>(pose)].state !=
                     static_cast<std::uint8_t>(setup::PoseCalibrationProcedure::PoseState::Pending) &&
                 b.status().poses.recording < 0;
        },
        10000));
    QCOMPARE(b.status().poses.poses[static_cast<std::size_t>(pose)].state,
             static_cast<std::uint8_t>(setup::PoseCalibrationProcedure::PoseState::Recorded));
    QVERIFY(allLocked(b.status().brakes_reported));
  }

  void theBrakesLockByThemselvesAfterTheTimeOut() {
    Bench b(fast());
    QVERIFY(QTest::qWaitFor([&] { return b.log().hasStatus; }, 10000));
    b.button()->click();
    QVERIFY(QTest::qWaitFor([&] { return b.status().placement_released; }, 10000));
    // When the tick released them (the GUI sees the status up to one drain pass later).
    const double releasedAt_s =
        b.status().time_s - (bedside::PlacementBrakes::kTimeout_s - b.status().placement_remaining_s);
    // 30 s of bedside time, 3 s of wall time in the fast mode.
    QVERIFY(QTest::qWaitFor([&] { return b.status().placement_timed_out; }, 60000));
    QVERIFY(!b.status().placement_released);
    QVERIFY2(b.status().time_s - releasedAt_s >= bedside::PlacementBrakes::kTimeout_s - 1e-6,
             qPrintable(QString("locked after %1 s").arg(b.status().time_s - releasedAt_s)));
    QVERIFY(QTest::qWaitFor([&] { return allLocked(b.status().brakes_reported); }, 10000));
    QVERIFY(!b.button()->isChecked());
    QVERIFY(b.wizard.posePage()->findChild<QLabel*>("placementLabel")->text().contains("time-out"));
  }

  void anEmergencyStopLocksThemAtOnce() {
    // At the bedside's own pace: the press must come while the brakes are still released, and at ten
    // times real time their 30 s time-out is 3 s of wall time, which a loaded machine can spend waiting.
    BedsideOptions paced = fast();
    paced.fast_factor = 1.0;
    Bench b(paced);
    QVERIFY(QTest::qWaitFor([&] { return b.log().hasStatus; }, 10000));
    b.button()->click();
    QVERIFY(QTest::qWaitFor([&] { return noneLocked(b.status().brakes_reported); }, 10000));

    const std::uint64_t pressed = b.controller.emergencyStop(EStopSource::Button);
    QVERIFY(
        QTest::qWaitFor([&] { return b.log().telemetry.size() > pressed + 5 && b.status().latched; }, 10000));
    QVERIFY(pressed >= 1);
    QVERIFY2(noneLocked(b.log().telemetry[pressed - 1].brakes_locked), "released before the press");
    for (std::size_t i = pressed; i < b.log().telemetry.size(); ++i) {
      QVERIFY2(allLocked(b.log().telemetry[i].brakes_locked), qPrintable(QString("record %1").arg(i)));
    }
    QVERIFY(!b.status().placement_released);
    QVERIFY(allLocked(b.status().brakes_reported));
    QVERIFY(!b.button()->isChecked());

    // While latched a release is refused; after the therapist's reset the brakes stay locked.
    b.session.placementBrakes(true);
    b.controller.therapistReset();
    QVERIFY(QTest::qWaitFor([&] { return !b.status().latched; }, 10000));
    const std::size_t reset = b.log().telemetry.size();
    QVERIFY(QTest::qWaitFor([&] { return b.log().telemetry.size() > reset + 10; }, 10000));
    QVERIFY(!b.status().placement_released);
    QVERIFY(allLocked(b.status().brakes_reported));
  }

  // The teach-in page has the same control; starting to teach locks the brakes (the averaging decides).
  void teachInReleasesUntilTheTeachingStarts() {
    Bench b(fast());
    b.session.enterTeachIn();
    QVERIFY(QTest::qWaitFor(
        [&] { return b.log().hasStatus && b.status().kind == bedside::ActivityKind::TeachIn; }, 10000));
    auto* release = b.wizard.teachInPage()->findChild<QPushButton*>("releaseBrakesButton");
    QVERIFY(release && release->isVisibleTo(b.wizard.teachInPage()));
    release->click();
    QVERIFY(QTest::qWaitFor([&] { return noneLocked(b.status().brakes_reported); }, 10000));
    b.wizard.teachInPage()->findChild<QPushButton*>("teach_mouth")->click();
    QVERIFY(QTest::qWaitFor([&] { return b.status().teach.taught[bedside::kTeachMouth]; }, 10000));
    QVERIFY(!b.status().placement_released);
    QVERIFY(allLocked(b.status().brakes_reported));
    QVERIFY(!release->isChecked());
  }

  void withSimulatedHandsTheReleaseIsIgnored() {
    Bench b(fast(), true);
    QVERIFY(b.session.simulatedHands());
    QVERIFY(!b.button()->isVisibleTo(b.wizard.posePage()));
    QVERIFY(!b.guide()->isHidden());
    QVERIFY(QTest::qWaitFor([&] { return b.log().hasStatus; }, 10000));
    const std::uint32_t before = b.status().commands;
    b.session.placementBrakes(true);
    QVERIFY(QTest::qWaitFor([&] { return b.status().commands > before; }, 10000));
    QVERIFY(!b.status().placement_released);
    QVERIFY(allLocked(b.log().telemetry.back().brakes_locked));
  }
};

QTEST_MAIN(TstPlacementBrakes)
#include "tst_placement_brakes.moc"
