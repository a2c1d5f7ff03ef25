// Schema migrations: a fresh file gets every table at the latest version in WAL mode; a frozen file of
// version 1 (tests/data) is upgraded on open with its data kept, a failed upgrade is undone as a whole,
// and an old file that is read-only is refused; files from a newer ReachStim or another program are
// refused and left byte-identical.
#include "app/storage/schema.h"
#include "app/storage/sql_trial_store.h"
#include "app/storage/trial_record_io.h"
#include "storage_test_support.h"
#include "tests/support/cli_process.h"

#include <QSqlDatabase>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace reachstim;
using namespace reachstim::storage;

namespace {

// A raw connection for looking at the file from outside the store.
class RawDb {
 public:
  explicit RawDb(const QString& path) : name_("raw-" + QString::number(++counter_)) {
    QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", name_);
    db.setDatabaseName(path);
    db.open();
  }
  ~RawDb() {
    QSqlDatabase::database(name_).close();
    QSqlDatabase::removeDatabase(name_);
  }
  QVariant scalar(const QString& sql) {
    QSqlQuery q(QSqlDatabase::database(name_));
    return q.exec(sql) && q.next() ? q.value(0) : QVariant();
  }
  QStringList column(const QString& sql) {
    QSqlQuery q(QSqlDatabase::database(name_));
    QStringList out;
    if (q.exec(sql)) {
      while (q.next()) {
        out << q.value(0).toString();
      }
    }
    return out;
  }
  bool exec(const QString& sql) { return QSqlQuery(QSqlDatabase::database(name_)).exec(sql); }

 private:
  static inline int counter_ = 0;
  QString name_;
};

}  // namespace

class TstStorageSchema : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  void freshFileHasEveryTableAtTheLatestVersion() {
    const QString path = dir_.filePath("fresh.sqlite");
    {
      auto store = SqlTrialStore::open(path);
      QVERIFY2(store.ok(), store.error().c_str());
      QCOMPARE((*store)->schemaVersion(), kLatestSchemaVersion);
      RawDb raw(path);  // a second connection while the store is open: WAL allows it
      QCOMPARE(raw.scalar("PRAGMA journal_mode").toString(), QString("wal"));
      QCOMPARE(raw.column("SELECT version FROM schema_migrations ORDER BY version"), QStringList({"1", "2"}));
      const QStringList tables =
          raw.column("SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name");
      for (const char* t : {"calibrations", "events", "movements", "patients", "samples", "schema_migrations",
                            "sessions", "trials"}) {
        QVERIFY2(tables.contains(t), t);
      }
      QVERIFY(raw.column("SELECT name FROM pragma_table_info('trials')").contains("samples_dropped"));
    }
    // Reopening applies nothing twice.
    auto again = SqlTrialStore::open(path);
    QVERIFY2(again.ok(), again.error().c_str());
    QCOMPARE((*again)->schemaVersion(), kLatestSchemaVersion);
    RawDb raw(path);
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM schema_migrations").toInt(), kLatestSchemaVersion);
  }

  void synchronousIsNormalOnTheStoreConnection() {
    // synchronous is per connection: check it through the store's own connection name.
    auto store = SqlTrialStore::open(dir_.filePath("sync.sqlite"));
    QVERIFY(store.ok());
    bool found = false;
    for (const QString& name : QSqlDatabase::connectionNames()) {
      if (name.startsWith("reachstim-storage-")) {
        QSqlQuery q(QSqlDatabase::database(name));
        QVERIFY(q.exec("PRAGMA synchronous") && q.next());
        QCOMPARE(q.value(0).toInt(), 1);  // 1 = NORMAL
        found = true;
      }
    }
    QVERIFY(found);
  }

  // A working copy of a frozen file from tests/data (the committed file itself is never opened).
  QString frozenCopy(const QString& name, const QString& as) {
    const QString path = dir_.filePath(as);
    QFile::remove(path);
    return QFile::copy(REACHSTIM_SOURCE_DIR "/tests/data/" + name, path) &&
                   QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner)
               ? path
               : QString();
  }

  void migrationOneIsStillTheReleasedOne() {
    // The frozen file was made from the released migration 1 (tests/data/make_schema_v1.py); the code must
    // still make exactly those tables, or a released migration was edited.
    const QString frozen = frozenCopy("schema_v1.sqlite", "frozen-schema.sqlite");
    QVERIFY(!frozen.isEmpty());
    const QString made = dir_.filePath("made-v1.sqlite");
    {
      OpenOptions v1;
      v1.target_version = 1;
      auto old = SqlTrialStore::open(made, v1);
      QVERIFY2(old.ok(), old.error().c_str());
      QCOMPARE((*old)->schemaVersion(), 1);
    }
    const QString tables = "SELECT type || ' ' || name || ': ' || sql FROM sqlite_master ORDER BY name";
    const QStringList want = RawDb(frozen).column(tables);
    QCOMPARE(want.size(), 9);  // 8 tables and the schema_migrations key's index
    QCOMPARE(RawDb(made).column(tables), want);
  }

  void frozenVersionOneFileIsUpgradedWithItsDataKept() {
    const QString path = frozenCopy("schema_v1.sqlite", "old.sqlite");
    QVERIFY(!path.isEmpty());
    auto store = SqlTrialStore::open(path);
    QVERIFY2(store.ok(), store.error().c_str());
    QCOMPARE((*store)->schemaVersion(), 2);
    QCOMPARE((*store)->recoveredTrials(), 1);  // the version-1 program was killed during trial 2
    auto info = (*store)->trialInfo(1);
    QVERIFY2(info.ok(), info.error().c_str());
    QCOMPARE(info->subject, QString("P-V1"));
    QCOMPARE(info->outcome, trials::TrialOutcome::Completed);
    QCOMPARE(info->samples, 50);
    QCOMPARE(info->samples_dropped, 0u);  // the new column's default for old rows
    auto record = (*store)->loadTrial(1);
    QVERIFY2(record.ok(), record.error().c_str());
    QCOMPARE(record->samples.size(), 50u);
    QCOMPARE(record->samples[49].angles[0], 0.49);
    QVERIFY(std::isnan(record->samples[0].reference[2]));
    QCOMPARE(record->events.size(), 2u);
    QCOMPARE(record->movements.size(), 1u);
    QCOMPARE(record->movements[0].outcome, motion::MovementOutcome::Reached);
    auto killed = (*store)->trialInfo(2);
    QVERIFY(killed.ok() && !killed->running);
    QCOMPARE(killed->outcome, trials::TrialOutcome::Interrupted);
    QCOMPARE(killed->end_s, 0.36);
    auto calibration = (*store)->lastGoodCalibration(1, "setup");
    QVERIFY(calibration.ok() && calibration->has_value());
    QCOMPARE((**calibration).result["rms_m"].toDouble(), 0.0125);
    RawDb raw(path);
    QCOMPARE(raw.column("SELECT version FROM schema_migrations ORDER BY version"), QStringList({"1", "2"}));
  }

  void aFailedMigrationIsRolledBackAsAWhole() {
    const QString path = frozenCopy("schema_v1.sqlite", "failing.sqlite");
    QVERIFY(!path.isEmpty());
    // Migration 2 adds two columns and then creates this index: it now fails half-way.
    { QVERIFY(RawDb(path).exec("CREATE INDEX trials_by_session ON trials(subject)")); }
    auto store = SqlTrialStore::open(path);
    QVERIFY(!store.ok());
    QVERIFY2(QString::fromStdString(store.error()).contains("upgrading"), store.error().c_str());
    QVERIFY2(QString::fromStdString(store.error()).contains("trials_by_session"), store.error().c_str());
    RawDb raw(path);
    QCOMPARE(raw.column("SELECT version FROM schema_migrations ORDER BY version"), QStringList({"1"}));
    const QStringList columns = raw.column("SELECT name FROM pragma_table_info('trials')");
    QVERIFY(!columns.contains("samples_dropped"));  // the first statements of the migration are undone too
    QVERIFY(!columns.contains("events_dropped"));
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM samples").toInt(), 60);
    QCOMPARE(raw.scalar("SELECT running FROM trials WHERE id = 2").toInt(), 1);  // nothing else happened
  }

  void anOldFileThatIsReadOnlyIsRefusedAndUntouched() {
    const QString path = frozenCopy("schema_v1.sqlite", "archived.sqlite");
    QVERIFY(!path.isEmpty());
    QVERIFY(QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::ReadGroup));
    const QByteArray before = storage_test::fileBytes(path);
    const QString pdf = dir_.filePath("archived.pdf");
    const auto report =
        reachstim::testing::runCli({"report", "--db", path, "--session", "last", "--out", pdf});
    QCOMPARE(report.exitCode, 2);
    QVERIFY2(report.err.contains("old schema version 1"), report.err.constData());
    const auto exported = reachstim::testing::runCli(
        {"export", "--db", path, "--trial", "1", "--out", dir_.filePath("archived")});
    QCOMPARE(exported.exitCode, 2);
    QVERIFY2(exported.err.contains("old schema version 1 and is read-only"), exported.err.constData());
    const auto check = reachstim::testing::runCli({"db", "check", "--db", path});
    QCOMPARE(check.exitCode, 1);
    QCOMPARE(check.json()["schema_version"].toInt(), 1);
    QCOMPARE(storage_test::fileBytes(path), before);
    QVERIFY(!QFile::exists(pdf));
  }

  void newerFileIsRefusedAndUntouched() {
    const QString path = dir_.filePath("newer.sqlite");
    { QVERIFY(SqlTrialStore::open(path).ok()); }
    {
      RawDb raw(path);
      QVERIFY(raw.exec("INSERT INTO schema_migrations VALUES (99, 'from the future', 'x')"));
      QVERIFY(raw.exec("PRAGMA wal_checkpoint(TRUNCATE)"));
    }
    const QByteArray before = storage_test::fileBytes(path);
    auto store = SqlTrialStore::open(path);
    QVERIFY(!store.ok());
    QVERIFY2(QString::fromStdString(store.error()).contains("newer ReachStim"), store.error().c_str());
    QCOMPARE(storage_test::fileBytes(path), before);
  }

  void foreignDatabaseIsRefusedAndUntouched() {
    const QString path = dir_.filePath("foreign.sqlite");
    {
      RawDb raw(path);
      QVERIFY(raw.exec("CREATE TABLE addresses (name TEXT)"));
      QVERIFY(raw.exec("INSERT INTO addresses VALUES ('not ours')"));
    }
    const QByteArray before = storage_test::fileBytes(path);
    auto store = SqlTrialStore::open(path);
    QVERIFY(!store.ok());
    QVERIFY2(QString::fromStdString(store.error()).contains("another program"), store.error().c_str());
    QCOMPARE(storage_test::fileBytes(path), before);
  }
};

QTEST_GUILESS_MAIN(TstStorageSchema)
#include "tst_storage_schema.moc"
