// The trial report files: contract headers, RFC 4180 quoting, '.' decimals in any locale, empty cells
// for "not controlled" references and missing tracker samples.
#include "app/reports/csv_writer.h"
#include "app/reports/trial_files.h"

#include <QLocale>
#include <QTemporaryDir>
#include <QtTest>

using namespace reachstim;

namespace {

QStringList readLines(const QString& path) {
  QFile f(path);
  f.open(QIODevice::ReadOnly | QIODevice::Text);
  return QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
}

trials::TrialRecord sampleTrial() {
  trials::TrialRecord trial;
  trial.subject = "S1";
  trial.trial = 2;
  trials::MovementResult m;
  m.name = "object";
  m.start_s = 1.0;
  m.end_s = 9.5;
  m.active_s = 6.25;
  m.target_g = {0.3, 0.1, -0.2};
  m.exo_g = {0.3, 0.1, -0.17};
  m.tracker_valid = false;
  m.slips = 1;
  trial.movements.push_back(m);
  TelemetryRecord s;
  s.time_s = 0.04;
  s.angles = {0.5, -0.25, 1.0};
  s.reference = {0.6, kNoReference, kNoReference};
  s.charge_uC = {1.0, 2.0, 3.0, 4.0};  // biceps, anterior, posterior, medial (channel order)
  s.brakes_locked = {false, true, true};
  s.active_joint = 0;
  s.phase = 2;
  s.movement = 0;
  trial.samples.push_back(s);
  trial.events.push_back(Event::make(0.04, EventKind::Info, "say \"hi\", then go"));
  return trial;
}

}  // namespace

class TstTrialFiles : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  void initTestCase() { QLocale::setDefault(QLocale(QLocale::German)); }  // decimal comma locale

  void quotesOnlyWhenNeeded() {
    QCOMPARE(reports::CsvWriter::quote("plain"), QString("plain"));
    QCOMPARE(reports::CsvWriter::quote("a,b"), QString("\"a,b\""));
    QCOMPARE(reports::CsvWriter::quote("say \"x\""), QString("\"say \"\"x\"\"\""));
    QCOMPARE(reports::CsvWriter::number(1.5, 2), QString("1.50"));
    QCOMPARE(reports::CsvWriter::number(std::nan(""), 2), QString());
  }

  void movementsFile() {
    const QString path = dir_.filePath("movements.csv");
    QString error;
    QVERIFY(reports::writeMovementsCsv(path, {sampleTrial()}, &error));
    const QStringList lines = readLines(path);
    QCOMPARE(lines.size(), 2);
    QVERIFY(
        lines[0].startsWith("subject,trial,movement,start_s,end_s,duration_s,target_x,target_y,target_z,"
                            "exo_x,exo_y,exo_z,tracker_x,tracker_y,tracker_z,slips"));
    const QStringList cells = lines[1].split(',');
    QCOMPARE(cells[2], QString("object"));
    QCOMPARE(cells[5], QString("6.250"));
    QCOMPARE(cells[11], QString("-0.17000"));
    QCOMPARE(cells[12], QString());  // tracker missing
    QCOMPARE(cells[15], QString("1"));
    QCOMPARE(cells[16].toDouble(), 0.03);  // |exo - target|
    // The columns added at the end: no brake locked again in this movement, so all six are empty.
    QVERIFY(
        lines[0].endsWith(",outcome,corrections,speed_at_lock_theta_u_deg_s,slide_after_lock_theta_u_deg,"
                          "speed_at_lock_phi_u_deg_s,slide_after_lock_phi_u_deg,speed_at_lock_theta_f_deg_s,"
                          "slide_after_lock_theta_f_deg"));
    QCOMPARE(cells.size(), 26);
    QCOMPARE(cells.mid(20), QStringList(6, QString()));

    // The shoulder locks 0.04 s later, 0.01 rad further on: 0.25 rad/s = 14.324 deg/s, '.' decimals.
    trials::TrialRecord locked = sampleTrial();
    locked.movements[0].start_s = 0.0;  // both samples inside the movement
    TelemetryRecord s = locked.samples[0];
    s.time_s = 0.08;
    s.angles[0] += 0.01;
    s.brakes_locked = {true, true, true};
    locked.samples.push_back(s);
    QVERIFY(reports::writeMovementsCsv(path, {locked}, &error));
    const QStringList lockedCells = readLines(path)[1].split(',');
    QCOMPARE(lockedCells[20], QString("14.324"));
    QCOMPARE(lockedCells[21], QString("0.000"));
    QCOMPARE(lockedCells[22], QString());  // phi_u never released: not moved
  }

  void timeseriesAndEventsFiles() {
    const QString ts = dir_.filePath("timeseries.csv");
    const QString ev = dir_.filePath("events.csv");
    QString error;
    QVERIFY(reports::writeTimeseriesCsv(ts, {sampleTrial()}, &error));
    QVERIFY(reports::writeEventsCsv(ev, {sampleTrial()}, &error));
    const QStringList lines = readLines(ts);
    QVERIFY(
        lines[0].startsWith("subject,trial,time_s,theta_u,phi_u,theta_f,ref_theta_u,ref_phi_u,ref_theta_f,"
                            "q_biceps,q_deltoid_ant,q_deltoid_med,q_deltoid_post,brake_theta_u,brake_phi_u,"
                            "brake_theta_f,phase"));
    const QStringList cells = lines[1].split(',');
    QCOMPARE(cells[3], QString("0.500000"));
    QCOMPARE(cells[7], QString());        // phi_u not controlled
    QCOMPARE(cells[11].toDouble(), 4.0);  // q_deltoid_med is the medial channel
    QCOMPARE(cells[12].toDouble(), 3.0);  // q_deltoid_post
    QCOMPARE(cells[13], QString("0"));    // shoulder brake released
    QCOMPARE(cells[16], QString("active:theta_u"));
    QCOMPARE(cells[17], QString("object"));
    QVERIFY(readLines(ev)[1].endsWith("\"say \"\"hi\"\", then go\""));
  }

  void reportsUnwritablePath() {
    QString error;
    QVERIFY(!reports::writeEventsCsv("/nonexistent-dir/events.csv", {sampleTrial()}, &error));
    QVERIFY(error.contains("nonexistent-dir"));
  }
};

QTEST_GUILESS_MAIN(TstTrialFiles)
#include "tst_trial_files.moc"
