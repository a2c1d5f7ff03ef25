// The fault matrix (docs/SAFETY.md "Faults from the command line"): every fault kind of `reachstim-cli
// trial --fault KIND@T` at three moments of S1's drinking task (early in a movement's activation ramp, in
// the middle of a movement, while every brake holds between movements), checked from the files written:
// an endangering fault leaves every charge 0 and every brake locked from the row one tick after it on, a
// safety_fault or emergency_stop event naming its cause within two ticks, and 2 s more on record; a lost
// tracker does not stop the task; an extra load is carried, or the trial ends in the safe state with the
// slips or the refused movement it caused reported.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "tests/support/cli_process.h"
#include "tests/support/trial_table.h"

#include <cmath>

namespace {

using reachstim::testing::CliRun;
using reachstim::testing::runCli;

constexpr double kTick = 0.04;

using reachstim::testing::firstRowAtOrAfter;
using reachstim::testing::readCsv;
using reachstim::testing::safeRow;
using reachstim::testing::Table;

QString rowText(const Table& ts, std::size_t row) {
  return row < ts.rows.size() ? ts.rows[row].join(',') : QString("(no row)");
}

}  // namespace

class TstCliFaults : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  double ramp_s_ = 0, middle_s_ = 0, hold_s_ = 0;  // the three moments, from a trial without faults
  double elbowRamp_s_ = 0;                         // early in the elbow's ramp-up (brake still locked)
  QString outcome_;                                // that trial's outcome

  CliRun trial(const QStringList& faults, const QString& out) {
    QStringList args{"trial", "--subject", "S1", "--out", out};
    for (const QString& f : faults) {
      args << "--fault" << f;
    }
    return runCli(args, 120000);
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    const QString out = dir_.filePath("no fault");
    const CliRun run = trial({}, out);
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QCOMPARE(run.json()["outcomes"].toArray().at(0).toString(), QString("completed"));
    outcome_ = "completed";
    const Table ts = readCsv(out + "/timeseries.csv");
    QVERIFY(!ts.rows.empty());
    // The movement to the object: its first active row and the middle of its active rows; the hold: the
    // middle of the first stretch after it outside any movement, every brake locked (the hand closes).
    std::size_t first = 0, last = 0;
    for (std::size_t i = 0; i < ts.rows.size(); ++i) {
      if (ts.at(i, "movement") == "object" && ts.at(i, "phase").startsWith("active")) {
        first = first == 0 ? i : first;
        last = i;
      }
    }
    std::size_t holdFrom = last + 1;
    while (holdFrom < ts.rows.size() && !(ts.at(holdFrom, "movement").isEmpty() && safeRow(ts, holdFrom))) {
      ++holdFrom;
    }
    std::size_t holdTo = holdFrom;
    while (holdTo < ts.rows.size() && ts.at(holdTo, "movement").isEmpty() && safeRow(ts, holdTo)) {
      ++holdTo;
    }
    QVERIFY2(first > 0 && last > first + 20 && holdTo > holdFrom + 10,
             qPrintable(QString("movement 'object' active rows %1..%2, hold %3..%4")
                            .arg(first)
                            .arg(last)
                            .arg(holdFrom)
                            .arg(holdTo)));
    for (std::size_t i = first; i <= last && elbowRamp_s_ == 0; ++i) {
      if (ts.at(i, "phase") == "ramp_up:theta_f" && ts.at(i + 5, "phase") == "ramp_up:theta_f") {
        elbowRamp_s_ = ts.number(i + 2, "time_s");
      }
    }
    QVERIFY2(elbowRamp_s_ > 0, "no elbow ramp-up in the movement to the object");
    ramp_s_ = ts.number(first + 3, "time_s");
    middle_s_ = ts.number((first + last) / 2, "time_s");
    hold_s_ = ts.number((holdFrom + holdTo) / 2, "time_s");
  }

  void endangeringFaultsStopSafelyWithinOneTick_data() {
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QString>("cause");  // what the event's message must say
    QTest::addColumn<QString>("brake");  // for brake_open: the brake that fails ("" otherwise)
    const struct {
      const char* kind;
      const char* cause;
      const char* brake;
    } kinds[] = {
        {"estop", "emergency stop from button", ""},
        {"encoder_freeze", "sensor data stale", ""},
        {"encoder_nan", "theta_u angle nan", ""},
        {"encoder_jump:theta_f", "theta_f encoder jumped", ""},
        {"stim_no_ack", "stimulator missed", ""},
        {"stim_unplugged", "stimulator missed", ""},
        {"brake_open:theta_u", "theta_u brake does not hold", "brake_theta_u"},
        {"brake_open:theta_f", "theta_f brake does not hold", "brake_theta_f"},
    };
    for (const auto& k : kinds) {
      for (const char* moment : {"ramp", "middle", "hold"}) {
        QTest::newRow(qPrintable(QString("%1 %2").arg(k.kind, moment)))
            << QString(k.kind) << QString(k.cause) << QString(k.brake);
      }
    }
  }
  void endangeringFaultsStopSafelyWithinOneTick() {
    QFETCH(QString, kind);
    QFETCH(QString, cause);
    QFETCH(QString, brake);
    const QString tag = QTest::currentDataTag();
    const double at = tag.endsWith("ramp") ? ramp_s_ : tag.endsWith("middle") ? middle_s_ : hold_s_;
    const QString out = dir_.filePath(tag);
    const CliRun run = trial({QString("%1@%2").arg(kind).arg(at, 0, 'f', 3)}, out);
    QVERIFY2(run.exitCode == 0, run.err.constData());  // the run worked; the outcome says how it ended
    const Table ts = readCsv(out + "/timeseries.csv");
    const Table events = readCsv(out + "/events.csv");
    QVERIFY(!ts.rows.empty() && !events.rows.empty());

    // The tick the fault acts from: its own, or for a failing brake the first tick it is told to hold.
    std::size_t from = firstRowAtOrAfter(ts, at);
    if (!brake.isEmpty()) {
      while (from < ts.rows.size() && ts.at(from, qPrintable(brake)) != "1") {
        ++from;
      }
    }
    const std::size_t check = from + 1;
    QVERIFY2(check < ts.rows.size(), qPrintable(QString("the files end before %1 s").arg(at)));
    for (std::size_t i = check; i < ts.rows.size(); ++i) {
      QVERIFY2(safeRow(ts, i), qPrintable(QString("fault at %1 s acting from %2 s; not safe: %3")
                                              .arg(at)
                                              .arg(ts.number(from, "time_s"))
                                              .arg(rowText(ts, i))));
    }
    // The event that names the cause, within two ticks of the tick the fault acts from.
    const double from_s = ts.number(from, "time_s");
    double stop_s = -1;
    for (std::size_t i = 0; i < events.rows.size() && stop_s < 0; ++i) {
      const QString k = events.at(i, "kind");
      if ((k == "safety_fault" || k == "emergency_stop") && events.number(i, "time_s") >= at - 1e-6) {
        stop_s = events.number(i, "time_s");
        QVERIFY2(events.at(i, "detail").contains(cause), qPrintable(events.rows[i].join(',')));
      }
    }
    QVERIFY2(stop_s >= from_s - 1e-6 && stop_s <= from_s + 2 * kTick + 1e-6,
             qPrintable(QString("stop event at %1 s for a fault acting from %2 s").arg(stop_s).arg(from_s)));
    // What the arm did after the stop is on record: 2 s more.
    QVERIFY2(ts.number(ts.rows.size() - 1, "time_s") >= stop_s + 2.0 - 1e-6,
             qPrintable(QString("recorded until %1 s, stop at %2 s")
                            .arg(ts.number(ts.rows.size() - 1, "time_s"))
                            .arg(stop_s)));
    QFile summary(out + "/summary.json");
    QVERIFY(summary.open(QIODevice::ReadOnly));
    QCOMPARE(QJsonDocument::fromJson(summary.readAll()).object()["outcomes"].toArray().at(0).toString(),
             QString("emergency_stop"));
    QVERIFY2(run.err.contains(cause.toUtf8()), run.err.constData());  // the cause on stderr too
  }

  void trackerLossDoesNotStopTheTask() {
    const QString out = dir_.filePath("tracker_lost");
    const CliRun run = trial({QString("tracker_lost@%1").arg(ramp_s_, 0, 'f', 3)}, out);
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const Table ts = readCsv(out + "/timeseries.csv");
    const Table events = readCsv(out + "/events.csv");
    // The camera really lost the marker: no tracker position 0.2 s after the fault (its latency) on.
    const std::size_t lost = firstRowAtOrAfter(ts, ramp_s_ + 0.2);
    QVERIFY(lost + 25 < ts.rows.size());
    for (std::size_t i = lost; i < ts.rows.size(); ++i) {
      QVERIFY2(ts.at(i, "tracker_x_k").isEmpty(), qPrintable(rowText(ts, i)));
    }
    for (const auto& e : events.rows) {
      QVERIFY2(e[events.column("kind")] != "safety_fault" && e[events.column("kind")] != "emergency_stop",
               qPrintable(e.join(',')));
    }
    QVERIFY2(run.json()["outcomes"].toArray().at(0).toString() == outcome_, run.out.constData());
  }

  void extraLoadIsCarriedOrEndsReportedInTheSafeState_data() {
    QTest::addColumn<QString>("fault");
    QTest::newRow("a cup on the shoulder") << "extra_load:theta_u:-3";
    QTest::newRow("the forearm pushed down") << "extra_load:theta_f:-2";
    QTest::newRow("the forearm pushed up") << "extra_load:theta_f:2";
    QTest::newRow("a push sideways") << "extra_load:phi_u:3";
  }
  void extraLoadIsCarriedOrEndsReportedInTheSafeState() {
    QFETCH(QString, fault);
    const QString out = dir_.filePath(QTest::currentDataTag());
    const CliRun run = trial({QString("%1@%2").arg(fault).arg(middle_s_, 0, 'f', 3)}, out);
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const Table ts = readCsv(out + "/timeseries.csv");
    const Table events = readCsv(out + "/events.csv");
    QVERIFY(!ts.rows.empty());
    const QString outcome = run.json()["outcomes"].toArray().at(0).toString();
    if (outcome == "completed") {
      return;  // carried
    }
    // Not carried: the slips or the refused movement it caused are on record after it.
    int slips = 0, faults = 0;
    for (const auto& e : events.rows) {
      const QString k = e[events.column("kind")];
      const bool after = e[events.column("time_s")].toDouble() >= middle_s_;
      slips += after && k == "brake_slip";
      faults += after && (k == "safety_fault" || k == "emergency_stop");
    }
    QVERIFY2(
        slips + faults > 0,
        qPrintable(QString("%1 with %2 slips and %3 faults reported").arg(outcome).arg(slips).arg(faults)));
    QVERIFY2(safeRow(ts, ts.rows.size() - 1), qPrintable(rowText(ts, ts.rows.size() - 1)));
  }

  // A load the locked brake cannot hold, on every joint, where no controller fights it: before the first
  // movement (every brake locked) and for the elbow during its ramp-up (the charge builds up against its
  // locked brake). The joint's slide is a recorded brake slip, and beyond the allowed slip a safe stop.
  void extraLoadSlidingThroughALockedBrakeIsASlipAndASafeStop_data() {
    QTest::addColumn<QString>("fault");
    QTest::addColumn<QString>("joint");
    QTest::addColumn<bool>("inElbowRamp");
    QTest::newRow("the forearm pushed down, all locked") << "extra_load:theta_f:-2"
                                                         << "theta_f" << false;
    QTest::newRow("the forearm pushed down, elbow ramp") << "extra_load:theta_f:-2"
                                                         << "theta_f" << true;
    QTest::newRow("a push sideways, all locked") << "extra_load:phi_u:3"
                                                 << "phi_u" << false;
    QTest::newRow("the arm pushed down, all locked") << "extra_load:theta_u:-7"
                                                     << "theta_u" << false;
  }
  void extraLoadSlidingThroughALockedBrakeIsASlipAndASafeStop() {
    QFETCH(QString, fault);
    QFETCH(QString, joint);
    QFETCH(bool, inElbowRamp);
    const double at_s = inElbowRamp ? elbowRamp_s_ : 0.5;
    const QString out = dir_.filePath(QString("slide %1").arg(QTest::currentDataTag()));
    const CliRun run = trial({QString("%1@%2").arg(fault).arg(at_s, 0, 'f', 3)}, out);
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const Table ts = readCsv(out + "/timeseries.csv");
    const Table events = readCsv(out + "/events.csv");
    double slip_s = -1, stop_s = -1;
    for (const auto& e : events.rows) {
      const QString k = e[events.column("kind")], detail = e[events.column("detail")];
      const double t = e[events.column("time_s")].toDouble();
      if (t >= at_s && slip_s < 0 && k == "brake_slip" && detail.contains(joint)) {
        slip_s = t;
      }
      if (t >= at_s && stop_s < 0 && k == "safety_fault" && detail.contains("brake slip on " + joint)) {
        stop_s = t;
      }
    }
    QVERIFY2(slip_s >= 0, qPrintable("no brake slip on " + joint + " recorded"));
    QVERIFY2(stop_s >= slip_s, qPrintable("no safe stop for the slip on " + joint));
    const std::size_t stopRow = firstRowAtOrAfter(ts, stop_s);
    QVERIFY(stopRow < ts.rows.size());
    for (std::size_t i = stopRow; i < ts.rows.size(); ++i) {
      QVERIFY2(safeRow(ts, i), qPrintable(rowText(ts, i)));
    }
  }

  void refusesWhatItCannotRead_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("says");
    QTest::newRow("unknown kind") << QStringList{"--fault", "meteor@3"} << "unknown fault 'meteor'";
    QTest::newRow("unknown joint") << QStringList{"--fault", "brake_open:knee@3"} << "unknown joint 'knee'";
    QTest::newRow("bad time") << QStringList{"--fault", "estop@later"} << "'later' is not a finite number";
    QTest::newRow("on hardware") << QStringList{"--fault",       "estop@3",
                                                "--stimulator",  "rehastim2:/dev/null",
                                                "--exoskeleton", "exoboard:/dev/null"}
                                 << "faults are drills for the virtual patient";
  }
  void refusesWhatItCannotRead() {
    QFETCH(QStringList, args);
    QFETCH(QString, says);
    const QString out = dir_.filePath(QString("refused %1").arg(QTest::currentDataTag()));
    const CliRun run = runCli(QStringList{"trial", "--subject", "S1", "--out", out} + args);
    QCOMPARE(run.exitCode, 2);
    QVERIFY2(run.err.startsWith("reachstim-cli trial: ") && run.err.contains(says.toUtf8()),
             run.err.constData());
    QVERIFY(!QFileInfo::exists(out));
  }
};

QTEST_GUILESS_MAIN(TstCliFaults)
#include "tst_cli_faults.moc"
