// Schema migrations: a fresh file gets every table at the latest version in WAL mode; a file left at
// version 1 is upgraded on open with its data kept; files from a newer ReachStim or another program are
// refused and left byte-identical.
#include "app/storage/schema.h"
#include "app/storage/sql_trial_store.h"
#include "app/storage/trial_record_io.h"
#include "storage_test_support.h"

#include <QSqlDatabase>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QTemporaryDir>
#include <QtTest>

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

  void versionOneFileIsUpgradedWithItsDataKept() {
    const QString path = dir_.filePath("old.sqlite");
    {
      OpenOptions v1;
      v1.target_version = 1;
      auto old = SqlTrialStore::open(path, v1);
      QVERIFY2(old.ok(), old.error().c_str());
      QCOMPARE((*old)->schemaVersion(), 1);
    }
    {
      RawDb raw(path);
      QVERIFY(!raw.column("SELECT name FROM pragma_table_info('trials')").contains("samples_dropped"));
      // A trial as a version-1 ReachStim wrote it.
      QVERIFY(
          raw.exec("INSERT INTO trials (subject, trial_number, task, started_at, running, outcome, end_s) "
                   "VALUES ('P-7', 4, 'drinking', '2026-01-05T10:00:00.000Z', 0, 'aborted', 0.04)"));
      QVERIFY(raw.exec("INSERT INTO samples (trial_id, seq, time_s, theta_u) VALUES (1, 0, 0.04, 0.5)"));
    }
    auto store = SqlTrialStore::open(path);
    QVERIFY2(store.ok(), store.error().c_str());
    QCOMPARE((*store)->schemaVersion(), 2);
    auto info = (*store)->trialInfo(1);
    QVERIFY2(info.ok(), info.error().c_str());
    QCOMPARE(info->subject, QString("P-7"));
    QCOMPARE(info->outcome, trials::TrialOutcome::Aborted);
    QCOMPARE(info->samples, 1);
    QCOMPARE(info->samples_dropped, 0u);  // the new column's default for old rows
    auto record = (*store)->loadTrial(1);
    QVERIFY2(record.ok(), record.error().c_str());
    QCOMPARE(record->samples.size(), 1u);
    QCOMPARE(record->samples[0].angles[0], 0.5);
    RawDb raw(path);
    QCOMPARE(raw.column("SELECT version FROM schema_migrations ORDER BY version"), QStringList({"1", "2"}));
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
