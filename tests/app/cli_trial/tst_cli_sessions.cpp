// Sessions of one patient differ as a person's do: `trial --db FILE --patient CODE --date D` runs the
// virtual patient as it is on that date after the sessions already stored (sim::sessionSubject), so the
// set-up finds other thresholds on another date, the same ones when a date is replayed, and the
// progress report over the sessions is not a flat line.
#include "tests/support/cli_process.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QtTest>

using namespace reachstim::testing;

namespace {

QJsonObject stimulationOf(const QString& dir) {
  QFile file(dir + "/calibration.json");
  if (!file.open(QIODevice::ReadOnly)) {
    return {};
  }
  return QJsonDocument::fromJson(file.readAll()).object().value("stimulation").toObject();
}

}  // namespace

class TstCliSessions : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  QJsonObject session(const QString& db, const QString& date, const QString& out) {
    const CliRun run = runCli({"trial", "--subject", "S3", "--db", dir_.filePath(db), "--patient", "P-7",
                               "--date", date, "--out", dir_.filePath(out)},
                              300000);
    if (run.exitCode != 0) {
      qWarning("%s", run.err.constData());
      return {};
    }
    return stimulationOf(dir_.filePath(out));
  }

 private slots:
  void sessionsDifferAndADateReplaysTheSamePerson() {
    const QJsonObject first = session("a.sqlite", "2026-03-02", "a1");
    const QJsonObject second = session("a.sqlite", "2026-03-09", "a2");
    QVERIFY(!first.isEmpty() && !second.isEmpty());
    QVERIFY2(first != second, "two sessions on different dates found the same thresholds");
    // The same first session in another clinic's database: the same person on the same day.
    QCOMPARE(session("b.sqlite", "2026-03-02", "b1"), first);

    const CliRun progress = runCli(
        {"progress", "--db", dir_.filePath("a.sqlite"), "--patient", "P-7", "--out", dir_.filePath("p")});
    QVERIFY2(progress.exitCode == 0, progress.err.constData());
    QFile csv(dir_.filePath("p/progress.csv"));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    const QList<QByteArray> rows = csv.readAll().trimmed().split('\n');
    QCOMPARE(rows.size(), 3);  // the header and one row per session
    // Beyond the id and the date: the sessions' errors, times and charges are not the same.
    QVERIFY2(rows[1].split(',').mid(2) != rows[2].split(',').mid(2), rows.join('\n').constData());
  }
};

QTEST_GUILESS_MAIN(TstCliSessions)
#include "tst_cli_sessions.moc"
