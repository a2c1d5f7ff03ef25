// The calibration wizard's pages show their model and emit intents: buttons are enabled only when the
// step allows them, clicks carry the selected muscle or pose, selection follows the next unfinished item,
// and the stimulation gate keeps Next disabled while a muscle is stimulated.
#include "widgets/wizard/intro_pages.h"
#include "widgets/wizard/pose_page.h"
#include "widgets/wizard/shoulder_page.h"
#include "widgets/wizard/teach_in_page.h"
#include "widgets/wizard/threshold_page.h"

#include <qcustomplot.h>

#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>

using namespace reachstim;
using namespace reachstim::wizard;

namespace {
QPushButton* button(QWidget& page, const char* name) {
  return page.findChild<QPushButton*>(name);
}
}  // namespace

class TstWizardPages : public QObject {
  Q_OBJECT
 private slots:
  // The pages write numbers in the default locale (widgets/indicators/screen_number.h); these checks read
  // English ones whatever the machine's locale.
  void initTestCase() { QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates)); }
  void thresholdButtonsFollowTheProcedure() {
    ThresholdPage page;
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    QCOMPARE(page.selectedMuscle(), static_cast<int>(index(Muscle::DeltoidMedial)));
    QVERIFY(button(page, "startButton")->isEnabled());
    QVERIFY(!button(page, "maximumButton")->isEnabled());
    QSignalSpy start(&page, &ThresholdPage::startRequested);
    QTest::mouseClick(button(page, "startButton"), Qt::LeftButton);
    QCOMPARE(start.count(), 1);
    QCOMPARE(start.at(0).at(0).toInt(), static_cast<int>(index(Muscle::DeltoidMedial)));

    ThresholdModel ramping;
    ramping.rampingMuscle = static_cast<int>(index(Muscle::DeltoidMedial));
    ramping.charge_uC = 12.5;
    ramping.patientSaysMax = true;
    page.setModel(ramping);
    QVERIFY(!button(page, "startButton")->isEnabled());
    QVERIFY(button(page, "visibleButton")->isEnabled());
    QVERIFY(button(page, "stopButton")->isEnabled());
    QVERIFY(page.findChild<QLabel*>("patientLabel")->text().contains("enough"));
    QSignalSpy maximum(&page, &ThresholdPage::maximumToleratedRequested);
    QTest::mouseClick(button(page, "maximumButton"), Qt::LeftButton);
    QCOMPARE(maximum.count(), 1);

    // The medial deltoid is done: the page moves on to the next muscle in the walk.
    ThresholdModel done;
    done.onsetFound[index(Muscle::DeltoidMedial)] = true;
    done.maximumFound[index(Muscle::DeltoidMedial)] = true;
    page.setModel(done);
    QCOMPARE(page.selectedMuscle(), static_cast<int>(index(Muscle::DeltoidAnterior)));
    QVERIFY(!page.isComplete());
  }

  void stimulationGateHoldsNext() {
    ThresholdPage page;
    ThresholdModel complete;
    complete.complete = true;
    QSignalSpy changed(&page, &QWizardPage::completeChanged);
    page.setModel(complete);
    QVERIFY(page.isComplete());
    page.setStimulating(true);
    QVERIFY(!page.isComplete());
    page.setStimulating(false);
    QVERIFY(page.isComplete());
    QCOMPARE(changed.count(), 3);
  }

  void poseSelectionFollowsTheNextPose() {
    PosePage page;
    PoseModel model;
    model.poses.resize(12);
    model.next = 0;
    page.setModel(model);
    QCOMPARE(page.selectedPose(), 0);
    QSignalSpy record(&page, &PosePage::recordRequested);
    QTest::mouseClick(button(page, "recordButton"), Qt::LeftButton);
    QCOMPARE(record.count(), 1);
    QCOMPARE(record.at(0).at(0).toInt(), 0);
    model.recording = 0;
    model.poses[0].state = PoseRow::State::Recording;
    page.setModel(model);
    QVERIFY(!button(page, "recordButton")->isEnabled());
    model.recording = -1;
    model.poses[0].state = PoseRow::State::Recorded;
    model.next = 1;
    page.setModel(model);
    QCOMPARE(page.selectedPose(), 1);
    page.selectPose(0);
    QVERIFY(button(page, "recordButton")->text().contains("Redo"));
    QVERIFY(!page.isComplete());
    model.hasFit = true;
    model.rms_m = 0.031;
    page.setModel(model);
    QVERIFY(page.isComplete());
    QVERIFY(page.findChild<QLabel*>("fitLabel")->text().contains("3.10 cm"));
    QVERIFY(page.findChild<QLabel*>("fitLabel")->text().contains("above"));
  }

  void shoulderAcceptNeedsAnIdentifiedModel() {
    ShoulderPage page;
    QVERIFY(!button(page, "acceptButton")->isEnabled());
    ShoulderModel model;
    model.recorded = true;
    model.identified = true;
    model.time_s = {0.0, 0.04, 0.08};
    model.measured_deg = {10, 11, 12};
    model.simulated_deg = {10, 11.1, 11.9};
    model.poles = {{0.9, 0.05}, {0.9, -0.05}, {0.0, 0.0}};
    model.fit_percent = 88.0;
    model.delay = 6;
    page.setModel(model);
    QCOMPARE(page.plot()->graph(0)->dataCount(), 3);
    QCOMPARE(page.plot()->graph(1)->dataCount(), 3);
    QVERIFY(page.findChild<QLabel*>("polesLabel")->text().contains("1 at the origin"));
    QSignalSpy accept(&page, &ShoulderPage::acceptRequestedByTherapist);
    QVERIFY(button(page, "acceptButton")->isEnabled());
    QTest::mouseClick(button(page, "acceptButton"), Qt::LeftButton);
    QCOMPARE(accept.count(), 1);
    QVERIFY(!page.isComplete());
    model.accepted = true;
    page.setModel(model);
    QVERIFY(page.isComplete());
  }

  void teachInNeedsBothPoses() {
    TeachInPage page;
    QSignalSpy teach(&page, &TeachInPage::teachRequested);
    QTest::mouseClick(button(page, "teach_mouth"), Qt::LeftButton);
    QCOMPARE(teach.at(0).at(0).toInt(), TeachInPage::kMouth);
    TeachInModel model;
    model.taught[TeachInPage::kMouth] = true;
    page.setModel(model);
    QVERIFY(!page.isComplete());
    model.taught[TeachInPage::kRest] = true;
    page.setModel(model);
    QVERIFY(page.isComplete());
    QVERIFY(!button(page, "releaseBrakesButton")->isVisibleTo(&page));
    page.setSimulatedHands(false);
    QVERIFY(button(page, "guide_rest")->isHidden());
    QVERIFY(button(page, "releaseBrakesButton")->isVisibleTo(&page));
    QSignalSpy release(&page, &TeachInPage::placementBrakesRequested);
    QTest::mouseClick(button(page, "releaseBrakesButton"), Qt::LeftButton);
    QCOMPARE(release.count(), 1);
  }

  // Without simulated hands the page offers the brake release; the button shows the reported state.
  void poseBrakeReleaseWithoutSimulatedHands() {
    PosePage page;
    QVERIFY(
        !button(page, "releaseBrakesButton")->isVisibleTo(&page));  // the virtual patient's hands by default
    page.setSimulatedHands(false);
    QVERIFY(button(page, "releaseBrakesButton")->isVisibleTo(&page));
    QVERIFY(button(page, "guideButton")->isHidden());
    QSignalSpy asked(&page, &PosePage::placementBrakesRequested);
    QTest::mouseClick(button(page, "releaseBrakesButton"), Qt::LeftButton);
    QCOMPARE(asked.count(), 1);
    QCOMPARE(asked.at(0).at(0).toBool(), true);
    PoseModel model;
    model.placement.released = true;
    model.placement.remaining_s = 27.4;
    page.setModel(model);
    QVERIFY(button(page, "releaseBrakesButton")->isChecked());
    QVERIFY(page.findChild<QLabel*>("placementLabel")->text().contains("27 s"));
    QTest::mouseClick(button(page, "releaseBrakesButton"), Qt::LeftButton);
    QCOMPARE(asked.at(1).at(0).toBool(), false);
    model.placement.released = false;
    model.placement.timedOut = true;
    page.setModel(model);
    QVERIFY(!button(page, "releaseBrakesButton")->isChecked());
    QVERIFY(page.findChild<QLabel*>("placementLabel")->text().contains("time-out"));
    model.placement.timedOut = false;
    model.latched = true;
    page.setModel(model);
    QVERIFY(!button(page, "releaseBrakesButton")->isEnabled());  // nothing to release in the safe state
  }

  void preflightProblemsBlockTheStart() {
    PreflightPage page;
    QVERIFY(page.isComplete());
    page.setModel({{"angle limits are empty"}, "virtual patient"});
    QVERIFY(!page.isComplete());
    QVERIFY(page.findChild<QLabel*>("preflightText")->text().contains("angle limits are empty"));
  }
};

QTEST_MAIN(TstWizardPages)
#include "tst_wizard_pages.moc"
