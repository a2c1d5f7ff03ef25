// The session report: its content (patient, calibration summary, trials and movement tables, errors in
// cm) checked as text, then the PDF written from it: a valid file whose page count grows with the
// session, and a clear error for a folder that does not exist. QTEST_MAIN, not GUILESS: QPdfWriter
// needs a QGuiApplication for its fonts (the offscreen platform is set by reachstim_add_test).
#include "app/reports/report_plot_painter.h"
#include "app/reports/session_report_pdf.h"
#include "app/storage/sql_trial_store.h"
#include "app/storage/trial_record_io.h"
#include "tests/app/storage/storage_test_support.h"

#include <QFile>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

using namespace reachstim;
using namespace reachstim::reports;
using namespace reachstim::storage;

namespace {

int pdfPages(const QByteArray& pdf) {
  return static_cast<int>(pdf.count("/Type /Page\n") + pdf.count("/Type /Page\r") +
                          pdf.count("/Type /Page "));
}

}  // namespace

class TstSessionReport : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  SessionReport sessionWith(int trials, const QString& file) {
    auto store = SqlTrialStore::open(dir_.filePath(file));
    const std::int64_t patient =
        (*store)->addPatient(Patient{0, "P-0042", "prefers the left side", {}}).value();
    const std::int64_t sessionId =
        (*store)
            ->addSession(SessionInfo{0, patient, QDate(2026, 3, 9), "A. Therapist", "spring 3", "5x5 cm"})
            .value();
    Calibration good;
    good.session_id = sessionId;
    good.kind = "setup";
    good.good = true;
    good.format_version = 2;
    good.result = QJsonObject{
        {"l_u", 0.3},
        {"thresholds_uC", QJsonArray{1.5, 2.5}},
        {"kinect", "K2"},
        {"stimulation", QJsonObject{{"biceps", QJsonObject{{"threshold_uC", 2.5}, {"max_uC", 6.5}}}}},
        {"shoulder_model", QJsonObject{{"b0", 0.02}, {"delay", 5}}}};
    (*store)->addCalibration(good);
    Calibration rejected = good;
    rejected.good = false;
    (*store)->addCalibration(rejected);
    // A real set-up, as the wizard stores it: calibration.json of a headless S1 set-up.
    QFile fixture(QFINDTESTDATA("data/s1_setup_calibration.json"));
    if (fixture.open(QIODevice::ReadOnly)) {
      Calibration setup = good;
      setup.format_version = 1;
      setup.result = QJsonDocument::fromJson(fixture.readAll()).object();
      (*store)->addCalibration(setup);
    }
    TrialStart start;
    start.session_id = sessionId;
    for (int n = 1; n <= trials; ++n) {
      trials::TrialRecord trial = storage_test::richTrial(30);
      trial.trial = n;
      for (int extra = 0; extra < 5; ++extra) {
        trial.movements.push_back(trial.movements[0]);
      }
      saveTrialRecord(**store, trial, start);
    }
    return loadSessionReport(**store, sessionId).value();
  }

 private slots:
  void contentNamesPatientCalibrationAndEveryMovement() {
    const SessionReport report = sessionWith(2, "content.sqlite");
    const auto sections = sessionReportSections(report);
    QCOMPARE(sections.size(), 3u + 2u + 1u);  // patient/session, calibration, trials, one per trial, appendix
    QVERIFY(sections[0].lines.contains("Patient: P-0042"));
    QVERIFY(sections[0].lines.contains("Exoskeleton: spring 3"));
    const QString calibration = sections[1].lines.join('\n');
    QVERIFY2(calibration.contains("setup (format 2, accepted"), qPrintable(calibration));
    QVERIFY(calibration.contains("rejected"));
    // The set-up in a therapist's units (values of data/s1_setup_calibration.json)...
    QVERIFY2(calibration.contains("Arm: upper arm 33.9 cm, forearm 34.6 cm, forearm link rotation 20.0 deg"),
             qPrintable(calibration));
    QVERIFY(calibration.contains("Kinematic calibration: RMS 0.46 cm"));
    QVERIFY(calibration.contains("Shoulder model: dead time 6 samples (240 ms), fit 99.0 %"));
    QVERIFY(calibration.contains("biceps: threshold 2.28 uC, maximum 6.48 uC"));
    QVERIFY(calibration.contains("deltoid_med: threshold 2.92 uC, maximum 8.32 uC"));
    QVERIFY(calibration.contains("Set-up time: 144 s"));
    // ... and no raw matrix: those are in the appendix, with what could not be read as a set-up.
    QVERIFY(!calibration.contains("R_bar"));
    QVERIFY(!calibration.contains("l_u = 0.3"));
    QVERIFY(calibration.contains("(its values are in the appendix)"));
    const QString appendix = sections.back().lines.join('\n');
    QCOMPARE(sections.back().heading, QString("Appendix: calibration values"));
    QVERIFY(appendix.contains("l_u = 0.3"));
    QVERIFY(appendix.contains("thresholds_uC = [1.5, 2.5]"));
    QVERIFY2(appendix.contains("stimulation.biceps: max_uC 6.5, threshold_uC 2.5"), qPrintable(appendix));
    QVERIFY(appendix.contains("shoulder_model: b0 0.02, delay 5"));
    QVERIFY(appendix.contains("shoulder_controller: R_bar ["));
    QCOMPARE(sections[2].tableRows.size(), 2u);
    QCOMPARE(sections[2].tableRows[0][2], QString("emergency_stop"));
    QCOMPARE(sections[2].tableRows[1][4], QString("8"));  // movements
    const auto& movements = sections[3].tableRows;
    QCOMPARE(movements.size(), 8u);
    QCOMPARE(movements[0][0], QString("object"));
    QCOMPARE(movements[0][2], QString("3.3"));  // |(0.01, -0.01, 0.03)| m = 3.3 cm
    QCOMPARE(movements[1][3], QString("-"));    // tracker invalid for the second movement
    QCOMPARE(movements[2][5], QString("aborted"));
    // The trial's task success and why not, under its heading (the trial ended in an emergency stop).
    QVERIFY2(sections[3].lines.contains("Task success: no: the trial did not complete (emergency_stop)"),
             qPrintable(sections[3].lines.join('\n')));
    QCOMPARE(sessionReportTitle(report), QString("ReachStim session 2026-03-09, patient P-0042"));
  }

  void everyTrialHasAnglePlotsAndChargePlots() {
    const SessionReport report = sessionWith(1, "plots.sqlite");
    const auto plots = sessionReportSections(report)[3].plots;
    QCOMPARE(plots.size(), 2u);
    QCOMPARE(plots[0].series.size(), std::size_t(kJointCount));
    QCOMPARE(plots[1].series.size(), std::size_t(kMuscleCount));
    const trials::TrialRecord trial = storage_test::richTrial(30);
    QCOMPARE(plots[0].series[2].points.size(), 30u);
    QCOMPARE(plots[0].series[2].points[7].x(), trial.samples[7].time_s);
    QCOMPARE(plots[0].series[2].points[7].y(), trial.samples[7].angles[2] * 180.0 / M_PI);
    QCOMPARE(plots[1].series[0].points[7].y(), trial.samples[7].charge_uC[0]);
    trials::TrialRecord longTrial = storage_test::richTrial(2 * kMaxPlotPoints + 1);
    QVERIFY(trialPlots(longTrial)[1].series[3].points.size() <= std::size_t(kMaxPlotPoints));
  }

  void pdfIsWrittenAndGrowsWithTheSession() {
    const QString small = dir_.filePath("small.pdf");
    auto pages = writeSessionPdf(sessionWith(1, "small.sqlite"), small);
    QVERIFY2(pages.ok(), pages.error().c_str());
    QVERIFY(*pages >= 1 && *pages <= 2);  // the trial's two plots may start the second page
    const QByteArray pdf = storage_test::fileBytes(small);
    QVERIFY(pdf.startsWith("%PDF-"));
    QVERIFY(pdf.trimmed().endsWith("%%EOF"));
    QCOMPARE(pdfPages(pdf), *pages);

    const QString big = dir_.filePath("big.pdf");
    auto many = writeSessionPdf(sessionWith(25, "big.sqlite"), big);
    QVERIFY2(many.ok(), many.error().c_str());
    QVERIFY(*many > 2);
    QCOMPARE(pdfPages(storage_test::fileBytes(big)), *many);
  }

  void plotTicksAreRoundAndCoverTheData() {
    // (11.4 - 0.3) / 5 = 2.22: the next step of 1, 2, 5 x 10^k is 5.
    QCOMPARE(niceTicks(0.3, 11.4, 5), (std::vector<double>{0.0, 5.0, 10.0, 15.0}));
    const std::vector<double> small = niceTicks(-0.04, 0.13, 5);
    const std::vector<double> expected{-0.05, 0.0, 0.05, 0.1, 0.15};
    QCOMPARE(small.size(), expected.size());
    for (std::size_t i = 0; i < small.size(); ++i) {
      QVERIFY(std::abs(small[i] - expected[i]) < 1e-12);
    }
    QCOMPARE(niceTicks(2.0, 2.0, 5), std::vector<double>{2.0});  // empty span: no steps
  }

  void missingFolderIsAnError() {
    auto pages = writeSessionPdf(QString("t"), {}, dir_.filePath("no/such/folder/report.pdf"));
    QVERIFY(!pages.ok());
    QVERIFY(QString::fromStdString(pages.error()).contains("does not exist"));
  }
};

QTEST_MAIN(TstSessionReport)
#include "tst_session_report.moc"
