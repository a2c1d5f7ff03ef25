// reachstim-cli track --replay DIR --out FILE.csv as an engineer runs it: the CSV's exact header, one row
// per frame and marker, empty positions when invalid; bad folders, missing files and unreadable images
// end with one line and exit code 2.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include "tests/support/cli_process.h"

using reachstim::testing::runCli;

namespace {
const QString kDemo = REACHSTIM_SOURCE_DIR "/resources/camera/demo_replay";
}

class TstCliTrack : public QObject {
  Q_OBJECT

 private slots:
  void theDemoRecordingGivesOneRowPerFrameAndMarker() {
    QTemporaryDir dir;
    const QString out = dir.filePath("markers.csv");
    const auto run = runCli({"track", "--replay", kDemo, "--out", out});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QCOMPARE(run.json().value("frames").toInt(), 20);
    QCOMPARE(run.json().value("valid").toInt(), 57);
    QFile file(out);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = file.readAll().trimmed().split('\n');
    QCOMPARE(lines.front(), QByteArray("frame,time_s,marker,valid,x_k,y_k,z_k"));
    QCOMPARE(lines.size(), 1 + 20 * 3);
    QCOMPARE(lines[1].left(15), QByteArray("0,0.0000,hand,1"));
    QCOMPARE(lines[1 + 6 * 3], QByteArray("6,0.2000,hand,0,,,"));  // hidden behind the box
    const QList<QByteArray> cup = lines[2].split(',');
    QCOMPARE(cup[2], QByteArray("cup"));
    QVERIFY(std::abs(cup[6].toDouble() - 1.05) < 0.012);  // z_k, m
  }

  void badInputIsOneLineAndExitTwo() {
    QTemporaryDir dir;
    const QString out = dir.filePath("markers.csv");
    QDir().mkpath(dir.filePath("empty"));
    QDir().mkpath(dir.filePath("broken"));
    for (const QString& name : QDir(kDemo).entryList(QDir::Files)) {
      if (name.endsWith(".png")) {
        QFile::link(kDemo + "/" + name, dir.filePath("broken/" + name));
      } else {
        QFile::copy(kDemo + "/" + name, dir.filePath("broken/" + name));
      }
    }
    QFile::remove(dir.filePath("broken/depth_004.png"));
    QFile garbage(dir.filePath("broken/depth_004.png"));
    QVERIFY(garbage.open(QIODevice::WriteOnly));
    garbage.write("no PNG");
    garbage.close();
    const QList<QStringList> cases{
        {"track", "--replay", dir.filePath("nowhere"), "--out", out},
        {"track", "--replay", dir.filePath("empty"), "--out", out},
        {"track", "--replay", dir.filePath("broken"), "--out", out},
        {"track", "--replay", kDemo},
        {"track", "--replay", kDemo, "--out", dir.filePath("no/such/dir/x.csv")},
    };
    for (const QStringList& args : cases) {
      const auto run = runCli(args);
      QVERIFY2(run.exitCode == 2, qPrintable(args.join(' ')));
      QVERIFY2(run.err.trimmed().count('\n') == 0 && !run.err.isEmpty(), run.err.constData());
      QVERIFY(run.err.startsWith("reachstim-cli track: "));
    }
    QVERIFY(runCli(cases[2]).err.contains("depth_004.png: not a readable image"));
  }
};

QTEST_GUILESS_MAIN(TstCliTrack)
#include "tst_cli_track.moc"
