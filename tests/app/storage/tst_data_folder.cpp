// The GUI's default database: one folder, ~/.local/share/ReachStim, and a database left in the old
// double folder (~/.local/share/ReachStim/ReachStim) moved there with its WAL, never over a newer one.
#include "app/storage/database_file.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

using namespace reachstim::storage;

namespace {

void writeFile(const QString& path, const QByteArray& bytes) {
  QDir().mkpath(QFileInfo(path).path());
  QFile file(path);
  QVERIFY(file.open(QIODevice::WriteOnly));
  file.write(bytes);
}

QByteArray readFile(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

}  // namespace

class TstDataFolder : public QObject {
  Q_OBJECT
  QTemporaryDir home_;

 private slots:
  void init() {
    QVERIFY(home_.isValid());
    QDir(home_.path()).removeRecursively();
    QDir().mkpath(home_.path());
    qputenv("XDG_DATA_HOME", home_.path().toUtf8());
    QCoreApplication::setOrganizationName("ReachStim");  // as the GUI's main() names itself
    QCoreApplication::setApplicationName("ReachStim");
  }

  void theDatabaseLivesInOneFolder() {
    QCOMPARE(defaultDatabasePath(), home_.path() + "/ReachStim/reachstim.sqlite");
    QVERIFY(QFileInfo(home_.path() + "/ReachStim").isDir());
  }

  void anOldDatabaseIsMovedWithItsJournal() {
    const QString old = home_.path() + "/ReachStim/ReachStim/reachstim.sqlite";
    writeFile(old, "old database");
    writeFile(old + "-wal", "pending frames");
    const QString path = defaultDatabasePath();
    QCOMPARE(readFile(path), QByteArray("old database"));
    QCOMPARE(readFile(path + "-wal"), QByteArray("pending frames"));
    QVERIFY(!QFileInfo::exists(old));
    QVERIFY(!QFileInfo::exists(old + "-wal"));
  }

  void aNewerDatabaseIsNeverOverwritten() {
    const QString old = home_.path() + "/ReachStim/ReachStim/reachstim.sqlite";
    writeFile(old, "old database");
    writeFile(home_.path() + "/ReachStim/reachstim.sqlite", "current database");
    const QString path = defaultDatabasePath();
    QCOMPARE(readFile(path), QByteArray("current database"));
    QCOMPARE(readFile(old), QByteArray("old database"));  // left where it is, for the therapist to see
  }
};

QTEST_GUILESS_MAIN(TstDataFolder)
#include "tst_data_folder.moc"
