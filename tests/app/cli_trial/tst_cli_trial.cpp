// reachstim-cli trial as other programs use it: the files it writes, their contract headers and keys, the
// figures in summary.json recomputed from movements.csv, calibration.json read back by fk (its residuals
// at the recorded poses are the stored rms_m), and bad input, bad calibration files among it.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>

#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>

#include "tests/support/cli_process.h"
#include "tests/support/trial_table.h"

#include <cmath>
#include <functional>

namespace {

using Run = reachstim::testing::CliRun;
using reachstim::testing::runCli;

QStringList lines(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) {
    return {};
  }
  return QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
}

QJsonObject jsonFile(const QString& path) {
  QFile f(path);
  f.open(QIODevice::ReadOnly);
  return QJsonDocument::fromJson(f.readAll()).object();
}

}  // namespace

class TstCliTrial : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  QDir trial_;  // one set-up and two drinking trials of S2, which the tests read and the bad files start from

  // `trial --calibration FILE`, where FILE holds `content`: refused with exit code 2 and one line on
  // stderr that names the problem (`says`), before anything is written.
  void expectCalibrationRefused(const QByteArray& content, const char* says) {
    QFile f(dir_.filePath("bad_calibration.json"));
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(content) == content.size());
    f.close();
    const QString out = dir_.filePath(QString("refused %1").arg(QTest::currentDataTag()));
    const Run run = runCli({"trial", "--subject", "S2", "--calibration", f.fileName(), "--out", out});
    QCOMPARE(run.exitCode, 2);
    QVERIFY(run.out.isEmpty());
    QVERIFY2(run.err.startsWith("reachstim-cli trial: ") && run.err.count('\n') == 1, run.err.constData());
    QVERIFY2(run.err.contains(says), run.err.constData());
    QVERIFY(!QFileInfo::exists(out));  // no trial files
  }

  // The good calibration.json with the value at `path` (e.g. stimulation, biceps, max_uC) replaced, or
  // removed when `value` is undefined.
  QByteArray withValue(const QStringList& path, const QJsonValue& value) {
    std::function<QJsonObject(QJsonObject, qsizetype)> edit = [&](QJsonObject o, qsizetype depth) {
      if (depth + 1 == path.size()) {
        if (value.isUndefined()) {
          o.remove(path[depth]);
        } else {
          o.insert(path[depth], value);
        }
      } else {
        o[path[depth]] = edit(o[path[depth]].toObject(), depth + 1);
      }
      return o;
    };
    return QJsonDocument(edit(jsonFile(trial_.filePath("calibration.json")), 0)).toJson();
  }

 private slots:
  void initTestCase() {
    dir_.setAutoRemove(qEnvironmentVariableIsEmpty("REACHSTIM_KEEP_TEST_FILES"));
    const QString out = dir_.filePath("trial");
    const Run run = runCli(
        {"trial", "--subject", "S2", "--task", "drinking", "--repeat", "2", "--seed", "3", "--out", out},
        240000);
    QVERIFY2(run.exitCode == 0, run.err.constData());
    trial_ = QDir(out);
  }

  void writesTheContractFiles() {
    const QDir& d = trial_;
    for (const char* f : {"movements.csv", "timeseries.csv", "events.csv", "calibration.json", "poses.csv",
                          "step_response.csv", "summary.json"}) {
      QVERIFY2(d.exists(f), f);
    }
    const QStringList movements = lines(d.filePath("movements.csv"));
    QVERIFY(
        movements[0].startsWith("subject,trial,movement,start_s,end_s,duration_s,target_x,target_y,target_z,"
                                "exo_x,exo_y,exo_z,tracker_x,tracker_y,tracker_z,slips"));
    QCOMPARE(movements.size(), 1 + 2 * 8);  // two trials of eight movements
    QVERIFY(lines(d.filePath("timeseries.csv"))[0].startsWith(
        "subject,trial,time_s,theta_u,phi_u,theta_f,ref_theta_u,ref_phi_u,ref_theta_f,q_biceps,q_deltoid_ant,"
        "q_deltoid_med,q_deltoid_post,brake_theta_u,brake_phi_u,brake_theta_f,phase"));
    QCOMPARE(lines(d.filePath("poses.csv"))[0], QString("theta_u,phi_u,theta_f,x_k,y_k,z_k"));
    QCOMPARE(lines(d.filePath("poses.csv")).size(), 13);
    QCOMPARE(lines(d.filePath("step_response.csv"))[0], QString("charge_uC,theta_u_rad"));

    const QJsonObject calibration = jsonFile(d.filePath("calibration.json"));
    for (const char* key :
         {"l_u", "l_f", "phi_f", "euler", "R_k", "t_k", "rms_m", "std_error", "iterations"}) {
      QVERIFY2(calibration["kinematics"].toObject().contains(key), key);
    }
    for (const char* m : {"biceps", "deltoid_ant", "deltoid_med", "deltoid_post"}) {
      const QJsonObject s = calibration["stimulation"].toObject()[m].toObject();
      QVERIFY2(s.contains("threshold_uC") && s.contains("max_uC"), m);
      QVERIFY(s["max_uC"].toDouble() > s["threshold_uC"].toDouble());
    }

    // summary.json's object figure equals the norm of the mean error vector over the `object` rows.
    const reachstim::testing::Table movementRows = reachstim::testing::readCsv(d.filePath("movements.csv"));
    double sum[3] = {0, 0, 0};
    int n = 0;
    for (std::size_t i = 0; i < movementRows.rows.size(); ++i) {
      if (movementRows.at(i, "movement") != "object") {
        continue;
      }
      for (int k = 0; k < 3; ++k) {
        sum[k] += movementRows.number(i, QByteArray("exo_").append("xyz"[k]).constData()) -
                  movementRows.number(i, QByteArray("target_").append("xyz"[k]).constData());
      }
      ++n;
    }
    QCOMPARE(n, 2);
    const double norm = std::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]) / n;
    const QJsonObject summary = jsonFile(d.filePath("summary.json"));
    const double reported = summary["via_exo"].toObject()["object"].toObject()["norm_of_mean_m"].toDouble();
    QVERIFY(std::abs(norm - reported) < 2e-5);  // the CSV keeps 10 um
    QCOMPARE(summary["completed"].toInt(), 2);

    // The kinematics object is what fk --params reads.
    QFile kin(dir_.filePath("params.json"));
    QVERIFY(kin.open(QIODevice::WriteOnly));
    kin.write(QJsonDocument(calibration["kinematics"].toObject()).toJson());
    kin.close();
    // fk at each recorded pose's angles, against the tracker's hand position mapped into the global frame
    // with the stored R_k and t_k (equation 3): the residuals' RMS is the stored rms_m.
    const QJsonObject k = calibration["kinematics"].toObject();
    const QJsonArray r = k["R_k"].toArray(), t = k["t_k"].toArray();
    QCOMPARE(r.size(), 9);
    QCOMPARE(t.size(), 3);
    const reachstim::testing::Table poses = reachstim::testing::readCsv(d.filePath("poses.csv"));
    double squared = 0.0;
    for (const QStringList& c : poses.rows) {
      const Run fk = runCli({"fk", "--params", kin.fileName(), "--angles", c.mid(0, 3).join(',')});
      QVERIFY2(fk.exitCode == 0, fk.err.constData());
      const QJsonArray position = fk.json()["position"].toArray();
      QCOMPARE(position.size(), 3);
      for (int row = 0; row < 3; ++row) {
        double global = t[row].toDouble();
        for (int col = 0; col < 3; ++col) {
          global += r[3 * row + col].toDouble() * c[3 + col].toDouble();
        }
        const double e = position[row].toDouble() - global;
        squared += e * e;
      }
    }
    const double rms = std::sqrt(squared / static_cast<double>(poses.rows.size()));
    QVERIFY2(
        std::abs(rms - k["rms_m"].toDouble()) < 1e-6,  // poses.csv keeps 8 decimals
        qPrintable(
            QString("fk residual RMS %1 m, calibration.json says %2 m").arg(rms).arg(k["rms_m"].toDouble())));

    // A later session starts from this calibration: no new set-up, so nothing recorded for it.
    const QString again = dir_.filePath("again");
    const Run rerun =
        runCli({"trial", "--subject", "S2", "--calibration", d.filePath("calibration.json"), "--out", again},
               240000);
    QVERIFY2(rerun.exitCode == 0, rerun.err.constData());
    const QStringList againMovements = lines(QDir(again).filePath("movements.csv"));
    QCOMPARE(againMovements.size(), 1 + 8);  // one drinking trial of eight movements
    QCOMPARE(againMovements[0], movements[0]);
    QCOMPARE(jsonFile(QDir(again).filePath("summary.json"))["completed"].toInt(), 1);
    QVERIFY(!QDir(again).exists("poses.csv"));
    const QJsonObject reread = jsonFile(QDir(again).filePath("calibration.json"));
    QCOMPARE(reread["stimulation"], calibration["stimulation"]);
    QCOMPARE(reread["shoulder_model"], calibration["shoulder_model"]);
  }

  void recordsIntoTheDatabaseWhileItRuns() {
    // The trial recorded through the recorder's queues exports to the same rows the trial wrote itself.
    const QString out = dir_.filePath("recorded");
    const QString db = dir_.filePath("trials.db");
    const Run run = runCli({"trial", "--subject", "S4", "--seed", "5", "--db", db, "--out", out}, 240000);
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const QString exported = dir_.filePath("exported");
    const Run exportRun = runCli({"export", "--db", db, "--trial", "last", "--out", exported});
    QVERIFY2(exportRun.exitCode == 0, exportRun.err.constData());
    for (const char* file : {"movements.csv", "timeseries.csv", "events.csv"}) {
      QCOMPARE(lines(QDir(exported).filePath(file)), lines(QDir(out).filePath(file)));
    }
    QCOMPARE(jsonFile(QDir(exported).filePath("trial.json"))["outcome"].toString(), QString("completed"));
    QCOMPARE(jsonFile(QDir(exported).filePath("trial.json"))["samples_dropped"].toInt(), 0);
  }

  void aPatientsRunsAreStoredSessionsThatReportAndProgressRead() {
    // Two runs of one patient on two dates, the second from the first's calibration: two sessions, each
    // with its calibration and trial, read by report and progress.
    const QString db = dir_.filePath("patient.db");
    const QString first = dir_.filePath("p7-first");
    Run run = runCli(
        {"trial", "--subject", "S1", "--db", db, "--patient", "P-7", "--date", "2026-03-02", "--out", first},
        240000);
    QVERIFY2(run.exitCode == 0, run.err.constData());
    run =
        runCli({"trial", "--subject", "S1", "--calibration", QDir(first).filePath("calibration.json"), "--db",
                db, "--patient", "P-7", "--date", "2026-03-09", "--out", dir_.filePath("p7-second")},
               240000);
    QVERIFY2(run.exitCode == 0, run.err.constData());

    const Run report = runCli({"report", "--db", db, "--session", "last", "--out", dir_.filePath("p7.pdf")});
    QVERIFY2(report.exitCode == 0, report.err.constData());
    QVERIFY(QFileInfo(dir_.filePath("p7.pdf")).size() > 1000);
    const QString progress = dir_.filePath("p7-progress");
    const Run progressRun = runCli({"progress", "--db", db, "--patient", "P-7", "--out", progress});
    QVERIFY2(progressRun.exitCode == 0, progressRun.err.constData());
    const QStringList rows = lines(QDir(progress).filePath("progress.csv"));
    QCOMPARE(rows.size(), 3);  // header + one row per session
    QVERIFY2(rows[1].contains("2026-03-02") && rows[2].contains("2026-03-09"), qPrintable(rows.join('|')));

    // The report is of that patient's second session (pdftotext: poppler-utils, as the PDF tests use; a
    // missing tool is a failure, scripts/install-deps.sh installs it).
    QVERIFY2(!QStandardPaths::findExecutable("pdftotext").isEmpty(),
             "pdftotext (poppler-utils) is not installed; scripts/install-deps.sh installs it");
    const Run text = reachstim::testing::runProgram("pdftotext", {dir_.filePath("p7.pdf"), "-"});
    QVERIFY2(text.exitCode == 0, text.err.constData());  // a PDF poppler cannot read fails here
    const QString content = QString::fromUtf8(text.out);
    QVERIFY2(content.contains("P-7") && content.contains("2026-03-09"), qPrintable(content.left(400)));
  }

  void refusesABadCalibrationFile_data() {
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("says");
    QFile good(trial_.filePath("calibration.json"));
    QVERIFY(good.open(QIODevice::ReadOnly));
    const QByteArray bytes = good.readAll();
    QTest::newRow("truncated") << bytes.left(bytes.size() / 2) << "is not valid JSON";
    QTest::newRow("empty") << QByteArray() << "is not valid JSON";
    QTest::newRow("an array") << QByteArray("[1, 2]") << "must contain a JSON object";
    const QJsonValue removed(QJsonValue::Undefined);
    QTest::newRow("no max_uC") << withValue({"stimulation", "biceps", "max_uC"}, removed)
                               << "stimulation.biceps.max_uC must be a finite number";
    QTest::newRow("no deltoid_post") << withValue({"stimulation", "deltoid_post"}, removed)
                                     << "stimulation.deltoid_post.threshold_uC must be a finite number";
    QTest::newRow("no kinematics") << withValue({"kinematics"}, removed) << "kinematics: ";
    // 127 mA x 500 us = 63.5 uC is all the stimulator can give: a larger maximum is a damaged or edited file.
    QTest::newRow("max over the device limit")
        << withValue({"stimulation", "deltoid_med", "max_uC"}, 63.6)
        << "stimulation.deltoid_med needs 0 <= threshold_uC < max_uC <= 63.5";
    QTest::newRow("max beyond a double")
        << withValue({"stimulation", "deltoid_ant", "max_uC"}, 12345.0).replace("12345", "1e999")
        << "is not valid JSON";
    const double threshold = jsonFile(trial_.filePath("calibration.json"))["stimulation"]
                                 .toObject()["biceps"]
                                 .toObject()["threshold_uC"]
                                 .toDouble();
    QTest::newRow("max below threshold") << withValue({"stimulation", "biceps", "max_uC"}, threshold / 2)
                                         << "stimulation.biceps needs 0 <= threshold_uC < max_uC";
    QTest::newRow("negative threshold") << withValue({"stimulation", "biceps", "threshold_uC"}, -1.0)
                                        << "stimulation.biceps needs 0 <= threshold_uC";
    QTest::newRow("threshold a string") << withValue({"stimulation", "biceps", "threshold_uC"}, "5.0")
                                        << "stimulation.biceps.threshold_uC must be a finite number";
    // JSON has no NaN: the parser refuses it.
    QTest::newRow("NaN max")
        << withValue({"stimulation", "biceps", "max_uC"}, 12345.0).replace("12345", "NaN")
        << "is not valid JSON";
    QTest::newRow("l_u a string") << withValue({"kinematics", "l_u"}, "0.3") << "kinematics: ";
    QTest::newRow("rms_m a string") << withValue({"kinematics", "rms_m"}, "small")
                                    << "kinematics.rms_m must be a finite number";
    QTest::newRow("shoulder delay a string")
        << withValue({"shoulder_model", "delay"}, "5") << "shoulder_model.delay must be a finite number";
    QTest::newRow("shoulder delay not whole")
        << withValue({"shoulder_model", "delay"}, 5.5) << "shoulder_model.delay must be a whole number";
    QTest::newRow("fit_percent a string") << withValue({"shoulder_model", "fit_percent"}, "98 %")
                                          << "shoulder_model.fit_percent must be a finite number";
    QTest::newRow("no mouth pose") << withValue({"poses", "mouth"}, removed) << "poses.mouth";
  }

  void refusesABadCalibrationFile() {
    QFETCH(QByteArray, content);
    QFETCH(QString, says);
    expectCalibrationRefused(content, qPrintable(says));
  }

  void patientOptionsNeedTheDatabase() {
    for (const QStringList& args : {QStringList{"trial", "--patient", "P-1", "--out", dir_.filePath("x")},
                                    QStringList{"trial", "--db", dir_.filePath("x.db"), "--date",
                                                "2026-03-02", "--out", dir_.filePath("x")},
                                    QStringList{"trial", "--db", dir_.filePath("x.db"), "--patient", "P-1",
                                                "--date", "2nd March", "--out", dir_.filePath("x")},
                                    QStringList{"trial", "--db", dir_.filePath("x.db"), "--patient", " ",
                                                "--out", dir_.filePath("x")}}) {
      const Run run = runCli(args);
      QCOMPARE(run.exitCode, 2);
      QVERIFY(run.out.isEmpty());
      QCOMPARE(run.err.count('\n'), 1);
      QVERIFY(!QFileInfo::exists(dir_.filePath("x.db")));  // refused before anything is created
    }
  }

  // On a subject that tires (S5 twice as fast), the fatigue watch warns in the fifth trial; with
  // --reidentify auto the shoulder is identified again before the sixth, on record in events.csv.
  void reidentifiesTheShoulderWhenTheFatigueWatchWarns() {
    const QString out = dir_.filePath("tired");
    // Without the tracker correction, as the README's fatigue figures were measured: with it, S5 raised
    // no warning in these six trials (its elbow corrections change what the first repetitions needed).
    const Run run = runCli({"trial", "--subject", "S5", "--repeat", "6", "--fatigue-factor", "2",
                            "--reidentify", "auto", "--no-tracker-correction", "--out", out},
                           240000);
    QCOMPARE(run.exitCode, 0);
    const QStringList events = lines(QDir(out).filePath("events.csv"));
    const auto warnings = std::count_if(events.begin(), events.end(),
                                        [](const QString& e) { return e.contains(",fatigue_warning,"); });
    QVERIFY2(warnings >= 1, qPrintable(run.err));
    const QJsonObject summary = jsonFile(QDir(out).filePath("summary.json"));
    QVERIFY2(summary["shoulder_reidentifications"].toInt() >= 1, qPrintable(run.err));
    QVERIFY(std::any_of(events.begin(), events.end(), [](const QString& e) {
      return e.contains("shoulder identified again before this trial");
    }));
    QVERIFY(run.err.contains("fatigue warning"));
  }

  void refusesBadInput() {
    for (const QStringList& args :
         {QStringList{"trial", "--subject", "S9", "--out", dir_.filePath("x")},
          QStringList{"trial", "--subject", "S1"},
          QStringList{"trial", "--subject", "S1", "--task", "juggling", "--out", "y"},
          QStringList{"trial", "--repeat", "0", "--out", "y"},
          QStringList{"trial", "--speed", "2", "--out", "y"},
          QStringList{"trial", "--reidentify", "sometimes", "--out", "y"},
          QStringList{"trial", "--fatigue-factor", "0.5", "--out", "y"},
          QStringList{"trial", "--rest", "-1", "--out", "y"},
          QStringList{"study", "--repeat", "-1", "--out", "y"}}) {
      const Run run = runCli(args);
      QCOMPARE(run.exitCode, 2);
      QVERIFY(run.out.isEmpty());
      QCOMPARE(run.err.count('\n'), 1);
    }
  }
};

QTEST_GUILESS_MAIN(TstCliTrial)
#include "tst_cli_trial.moc"
