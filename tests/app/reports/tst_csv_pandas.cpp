// The report files read back by a real CSV consumer (pandas, Debian python3-pandas): quoted fields with
// commas and quotes, empty cells for missing values, '.' decimals even when the writer's locale uses ','.
#include "app/reports/trial_files.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

using namespace reachstim;

namespace {

// Debian's interpreter: the one python3-pandas is installed for (a user's PATH may point elsewhere).
constexpr const char* kPython = "/usr/bin/python3";

const char* kReader = R"(
import json, math, sys
import pandas as pd
d = sys.argv[1]
m = pd.read_csv(d + '/movements.csv')
t = pd.read_csv(d + '/timeseries.csv')
e = pd.read_csv(d + '/events.csv')
nan = lambda v: None if isinstance(v, float) and math.isnan(v) else v
print(json.dumps({
  'movement_columns': list(m.columns), 'movement': m['movement'].tolist(),
  'duration_s': m['duration_s'].tolist(), 'exo_z': m['exo_z'].tolist(),
  'tracker_x': [nan(v) for v in m['tracker_x'].tolist()],
  'ts_rows': len(t), 'theta_u': t['theta_u'].tolist(), 'ref_phi_u': [nan(v) for v in t['ref_phi_u'].tolist()],
  'q_deltoid_med': t['q_deltoid_med'].tolist(), 'phase': t['phase'].tolist(),
  'detail': e['detail'].tolist(), 'kind': e['kind'].tolist()}))
)";

trials::TrialRecord trial() {
  trials::TrialRecord r;
  r.subject = "S1";
  r.trial = 1;
  for (int i = 0; i < 2; ++i) {
    trials::MovementResult m;
    m.name = i == 0 ? "object" : "mouth";
    m.active_s = 6.5 + i;
    m.exo_g = {0.4, 0.1, -0.2 - 0.01 * i};
    m.tracker_valid = i == 1;
    m.tracker_g = {0.41, 0.1, -0.2};
    r.movements.push_back(m);
  }
  for (int k = 0; k < 3; ++k) {
    TelemetryRecord s;
    s.time_s = 0.04 * k;
    s.angles = {0.25 * k, 0.0, 1.0};
    s.reference = {0.5, kNoReference, kNoReference};
    s.charge_uC = {0.0, 0.0, 0.0, 1.5 * k};
    s.active_joint = 0;
    s.phase = 2;
    s.movement = 0;
    r.samples.push_back(s);
  }
  r.events.push_back(Event::make(0.0, EventKind::Confirmation, "answered \"GO\", then waited"));
  r.events.push_back(Event::make(0.04, EventKind::BrakeSlip, "brake slip on phi_u"));
  return r;
}

}  // namespace

class TstCsvPandas : public QObject {
  Q_OBJECT
 private slots:
  void pandasReadsWhatWeWrite() {
    QLocale::setDefault(QLocale(QLocale::Italian));  // decimal comma: the files must not follow it
    QTemporaryDir dir;
    QString error;
    const std::vector<trials::TrialRecord> trials{trial()};
    QVERIFY(reports::writeMovementsCsv(dir.filePath("movements.csv"), trials, &error));
    QVERIFY(reports::writeTimeseriesCsv(dir.filePath("timeseries.csv"), trials, &error));
    QVERIFY(reports::writeEventsCsv(dir.filePath("events.csv"), trials, &error));

    QProcess python;
    python.start(kPython, {"-c", kReader, dir.path()});
    QVERIFY2(python.waitForFinished(60000), "python3 did not finish");
    QVERIFY2(python.exitCode() == 0, python.readAllStandardError().constData());
    const QJsonObject j = QJsonDocument::fromJson(python.readAllStandardOutput()).object();

    QCOMPARE(j["movement_columns"].toArray().first().toString(), QString("subject"));
    QCOMPARE(j["movement"].toArray(), (QJsonArray{"object", "mouth"}));
    QCOMPARE(j["duration_s"].toArray(), (QJsonArray{6.5, 7.5}));
    QCOMPARE(j["exo_z"].toArray(), (QJsonArray{-0.2, -0.21}));
    QVERIFY(j["tracker_x"].toArray()[0].isNull());  // no tracker sample: an empty cell, not 0
    QCOMPARE(j["tracker_x"].toArray()[1].toDouble(), 0.41);
    QCOMPARE(j["ts_rows"].toInt(), 3);
    QCOMPARE(j["theta_u"].toArray(), (QJsonArray{0.0, 0.25, 0.5}));
    QVERIFY(j["ref_phi_u"].toArray()[2].isNull());  // joint not controlled
    QCOMPARE(j["q_deltoid_med"].toArray(), (QJsonArray{0.0, 1.5, 3.0}));
    QCOMPARE(j["phase"].toArray()[0].toString(), QString("active:theta_u"));
    QCOMPARE(j["detail"].toArray()[0].toString(), QString("answered \"GO\", then waited"));
    QCOMPARE(j["kind"].toArray()[1].toString(), QString("brake_slip"));
  }
};

QTEST_GUILESS_MAIN(TstCsvPandas)
#include "tst_csv_pandas.moc"
