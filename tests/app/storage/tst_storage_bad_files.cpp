// Files the store must refuse without crashing and without touching them: garbage, a truncated database,
// a damaged schema page, a read-only file or folder, a path that cannot exist; and a full disk
// (emulated with PRAGMA max_page_count), after which what was committed is still there.
#include "app/storage/sql_trial_store.h"
#include "app/storage/trial_record_io.h"
#include "storage_test_support.h"

#include <QDir>
#include <QFileInfo>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QtTest>

using namespace reachstim;
using namespace reachstim::storage;

namespace {

QByteArray garbage(int size, quint32 seed) {
  QRandomGenerator rng(seed);
  QByteArray bytes(size, '\0');
  for (char& c : bytes) {
    c = static_cast<char>(rng.bounded(256));
  }
  return bytes;
}

bool contains(const std::string& text, const char* what) {
  return QString::fromStdString(text).contains(what, Qt::CaseInsensitive);
}

}  // namespace

class TstStorageBadFiles : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  // A closed, fully checkpointed database holding one trial of `samples` samples.
  QString goodDatabase(const QString& name, int samples = 2000) {
    const QString path = dir_.filePath(name);
    auto store = SqlTrialStore::open(path);
    if (!store || !saveTrialRecord(**store, storage_test::richTrial(samples))) {
      return {};
    }
    return path;  // closing the last connection checkpoints and removes the -wal
  }

  void expectRefusedUntouched(const QString& path, const char* message) {
    const QByteArray before = storage_test::fileBytes(path);
    for (OpenMode mode : {OpenMode::ReadWrite, OpenMode::ReadOnly}) {
      OpenOptions options;
      options.mode = mode;
      auto store = SqlTrialStore::open(path, options);
      QVERIFY(!store.ok());
      QVERIFY2(contains(store.error(), message), store.error().c_str());
      QVERIFY2(contains(store.error(), "left untouched"), store.error().c_str());
    }
    QCOMPARE(storage_test::fileBytes(path), before);
    QVERIFY(!QFileInfo::exists(path + "-wal"));
  }

 private slots:
  void garbageIsRefusedAndLeftByteIdentical() {
    const QString path = dir_.filePath("garbage.sqlite");
    QVERIFY(storage_test::writeBytes(path, garbage(8192, 7)));
    expectRefusedUntouched(path, "not a SQLite database");
  }

  void textFileIsRefused() {
    const QString path = dir_.filePath("notes.sqlite");
    QVERIFY(storage_test::writeBytes(path, "patient notes, not a database\n"));
    expectRefusedUntouched(path, "not a SQLite database");
  }

  void truncatedDatabaseIsRefusedAndLeftByteIdentical() {
    const QString path = goodDatabase("truncated.sqlite");
    QVERIFY(!path.isEmpty());
    const QByteArray whole = storage_test::fileBytes(path);
    QVERIFY(whole.size() > 16 * 4096);
    QVERIFY(storage_test::writeBytes(path, whole.left(whole.size() / 2 + 100)));  // mid-page
    expectRefusedUntouched(path, "truncated");
    QVERIFY(storage_test::writeBytes(path, whole.left(8 * 4096)));  // on a page boundary
    expectRefusedUntouched(path, "truncated");
    QVERIFY(storage_test::writeBytes(path, whole.left(60)));  // inside the header
    expectRefusedUntouched(path, "truncated");
  }

  void damagedSchemaPageIsRefusedAndLeftByteIdentical() {
    const QString path = goodDatabase("damaged.sqlite");
    QVERIFY(!path.isEmpty());
    QByteArray bytes = storage_test::fileBytes(path);
    bytes.replace(100, 4096 - 100, garbage(4096 - 100, 11));  // page 1 after the header: sqlite_master
    QVERIFY(storage_test::writeBytes(path, bytes));
    const QByteArray before = storage_test::fileBytes(path);
    auto store = SqlTrialStore::open(path);
    QVERIFY(!store.ok());
    QVERIFY2(contains(store.error(), "left untouched"), store.error().c_str());
    QCOMPARE(storage_test::fileBytes(path), before);
  }

  void readOnlyFileIsRefusedForWritingButReadable() {
    const QString path = goodDatabase("readonly.sqlite", 50);
    QVERIFY(!path.isEmpty());
    QVERIFY(QFile::setPermissions(path, QFile::ReadOwner | QFile::ReadGroup | QFile::ReadOther));
    const QByteArray before = storage_test::fileBytes(path);
    auto store = SqlTrialStore::open(path);
    QVERIFY(!store.ok());
    QVERIFY2(contains(store.error(), "read-only"), store.error().c_str());
    OpenOptions readOnly;
    readOnly.mode = OpenMode::ReadOnly;
    auto reader = SqlTrialStore::open(path, readOnly);
    QVERIFY2(reader.ok(), reader.error().c_str());
    auto trial = (*reader)->loadTrial(1);
    QVERIFY2(trial.ok(), trial.error().c_str());
    QCOMPARE(trial->samples.size(), 50u);
    // Writing through a read-only connection fails with a message, not a crash.
    QVERIFY(!(*reader)->beginTrial(TrialStart{}).ok());
    reader = Error{"closed"};
    QCOMPARE(storage_test::fileBytes(path), before);
    QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner);
  }

  void readOnlyFolderAndImpossiblePathsAreRefused() {
    const QString folder = dir_.filePath("locked");
    QVERIFY(QDir().mkpath(folder));
    QVERIFY(QFile::setPermissions(folder,
                                  QFile::ReadOwner | QFile::ExeOwner | QFile::ReadOther | QFile::ExeOther));
    auto inLocked = SqlTrialStore::open(folder + "/new.sqlite");
    QVERIFY(!inLocked.ok());
    QVERIFY2(contains(inLocked.error(), "read-only"), inLocked.error().c_str());
    QVERIFY(!QFileInfo::exists(folder + "/new.sqlite"));
    QFile::setPermissions(folder, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);

    const QString file = dir_.filePath("plain-file");
    QVERIFY(storage_test::writeBytes(file, "x"));
    auto underFile = SqlTrialStore::open(file + "/db.sqlite");
    QVERIFY(!underFile.ok());
    QVERIFY2(contains(underFile.error(), "not a folder"), underFile.error().c_str());

    auto aFolder = SqlTrialStore::open(dir_.path());
    QVERIFY(!aFolder.ok());
    QVERIFY2(contains(aFolder.error(), "not a file"), aFolder.error().c_str());

    QVERIFY(!SqlTrialStore::open("").ok());
    OpenOptions readOnly;
    readOnly.mode = OpenMode::ReadOnly;
    auto missing = SqlTrialStore::open(dir_.filePath("missing.sqlite"), readOnly);
    QVERIFY(!missing.ok());
    QVERIFY(!QFileInfo::exists(dir_.filePath("missing.sqlite")));
  }

  void fullDiskFailsTheBatchAndKeepsWhatWasCommitted() {
    const QString path = dir_.filePath("full.sqlite");
    { QVERIFY(SqlTrialStore::open(path).ok()); }
    OpenOptions capped;
    capped.max_page_count = 40;  // 160 kB: a few thousand samples
    auto store = SqlTrialStore::open(path, capped);
    QVERIFY2(store.ok(), store.error().c_str());
    TrialStart start;
    start.subject = "S1";
    start.task = "drinking";
    auto id = (*store)->beginTrial(start);
    QVERIFY(id.ok());
    const trials::TrialRecord trial = storage_test::richTrial(100);
    int committed = 0;
    Status last = Done{};
    for (int batch = 0; batch < 1000 && last.ok(); ++batch) {
      last = (*store)->appendTelemetry(*id, trial.samples, {});
      committed += last.ok() ? 100 : 0;
    }
    QVERIFY(!last.ok());
    QVERIFY2(contains(last.error(), "full"), last.error().c_str());
    QVERIFY(committed > 0);
    // The failed batch is rolled back as a whole; the store still answers.
    auto info = (*store)->trialInfo(*id);
    QVERIFY2(info.ok(), info.error().c_str());
    QCOMPARE(info->samples, committed);
    QVERIFY(!(*store)->appendTelemetry(*id, trial.samples, {}).ok());
    store = Error{"closed"};
    // Without the cap (space freed), the trial is recovered as interrupted with every committed sample.
    auto reopened = SqlTrialStore::open(path);
    QVERIFY2(reopened.ok(), reopened.error().c_str());
    QCOMPARE((*reopened)->recoveredTrials(), 1);
    auto loaded = (*reopened)->loadTrial(*id);
    QVERIFY(loaded.ok());
    QCOMPARE(loaded->outcome, trials::TrialOutcome::Interrupted);
    QCOMPARE(static_cast<int>(loaded->samples.size()), committed);
    auto problems = (*reopened)->integrityCheck();
    QVERIFY(problems.ok());
    QCOMPARE(*problems, QStringList{"ok"});
  }
};

QTEST_GUILESS_MAIN(TstStorageBadFiles)
#include "tst_storage_bad_files.moc"
