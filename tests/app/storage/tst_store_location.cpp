// A database location: a path is a SQLite file, postgresql://USER[:PASSWORD]@HOST[:PORT]/DBNAME a server;
// a malformed address is refused with the part that is wrong, and no message shows the password.
#include "app/storage/store_location.h"

#include <QtTest>

using namespace reachstim::storage;

class TstStoreLocation : public QObject {
  Q_OBJECT

 private slots:
  void pathsAreFilesAndUrlsAreServers() {
    QVERIFY(!isServerUrl("/var/lib/reachstim/clinic.sqlite"));
    QVERIFY(!isServerUrl("postgresql.sqlite"));
    QVERIFY(isServerUrl("postgresql://u@h/db"));
    QVERIFY(isServerUrl("postgres://u@h/db"));
  }

  void everyPartIsRead() {
    auto full = parseServerUrl("postgresql://ward%203:p%40ss%3Aw@db.clinic.example:6543/reach_stim");
    QVERIFY2(full.ok(), full.error().c_str());
    QCOMPARE(full->user, QString("ward 3"));
    QCOMPARE(full->password, QString("p@ss:w"));
    QCOMPARE(full->host, QString("db.clinic.example"));
    QCOMPARE(full->port, 6543);
    QCOMPARE(full->database, QString("reach_stim"));
    auto plain = parseServerUrl("postgresql://reachstim@10.1.2.3/reachstim");
    QVERIFY2(plain.ok(), plain.error().c_str());
    QCOMPARE(plain->port, 5432);
    QVERIFY(plain->password.isEmpty());  // libpq then reads ~/.pgpass
  }

  void malformedAddressesSayWhatIsWrong() {
    const std::pair<const char*, const char*> cases[] = {
        {"postgresql://h/db", "no user"},
        {"postgresql://u:secret@/db", "no host"},
        {"postgresql://u:secret@h", "no database name"},
        {"postgresql://u:secret@h/a/b", "no database name"},
        {"postgresql://u:secret@h/db?sslmode=disable", "not supported"},
        {"postgresql://u:secret@h:port/db", "cannot be read"},
    };
    for (const auto& [url, why] : cases) {
      auto parsed = parseServerUrl(url);
      QVERIFY2(!parsed.ok(), url);
      QVERIFY2(parsed.error().find(why) != std::string::npos, parsed.error().c_str());
      QVERIFY2(parsed.error().find("secret") == std::string::npos, parsed.error().c_str());
    }
  }

  void shownWithoutThePassword() {
    QCOMPARE(displayLocation("postgresql://u:secret@h:5433/db"), QString("postgresql://u@h:5433/db"));
    QCOMPARE(absoluteLocation("postgresql://u:secret@h/db"), QString("postgresql://u@h/db"));
    QCOMPARE(displayLocation("relative.sqlite"), QString("relative.sqlite"));
    QVERIFY(absoluteLocation("relative.sqlite").startsWith('/'));
  }
};

QTEST_GUILESS_MAIN(TstStoreLocation)
#include "tst_store_location.moc"
