// The --gaze spec (app/backends/gaze_spec.h): mouse by default, pupil:tcp://HOST:PORT[/SURFACE] parsed
// into the Pupil client's options, one-line errors for the rest, and a Pupil source made against the
// fake Pupil of tests/support/fake_pupil.h.
#include "app/backends/gaze_spec.h"
#include "tests/support/fake_pupil.h"

#include <QtTest>

using namespace reachstim;

class TstGazeSpec : public QObject {
  Q_OBJECT
 private slots:
  void mouseIsTheDefault() {
    for (const char* spec : {"", "mouse"}) {
      auto parsed = backends::parseGazeSpec(spec);
      QVERIFY(parsed && !parsed.value().has_value());
      auto made = backends::makeGazeSource(spec);
      QVERIFY(made && made.value() == nullptr);
    }
  }

  void pupilSpecs() {
    auto full = backends::parseGazeSpec("pupil:tcp://192.168.1.20:50021/monitor");
    QVERIFY(full && full.value().has_value());
    QCOMPARE(QString::fromStdString(full.value()->host), QString("192.168.1.20"));
    QCOMPARE(full.value()->remote_port, std::uint16_t(50021));
    QCOMPARE(QString::fromStdString(full.value()->surface), QString("monitor"));
    auto plain = backends::parseGazeSpec("pupil:tcp://localhost:50020");
    QVERIFY(plain && plain.value().has_value());
    QCOMPARE(QString::fromStdString(plain.value()->surface), QString("screen"));
  }

  void badSpecs_data() {
    QTest::addColumn<QString>("spec");
    for (const char* s : {"tobii", "pupil:", "pupil:tcp://", "pupil:tcp://host", "pupil:tcp://host:0",
                          "pupil:tcp://host:70000", "pupil:tcp://host:50020/", "pupil:tcp://:50020",
                          "pupil:udp://host:50020", "pupil:tcp://host:5x"}) {
      QTest::newRow(s) << QString(s);
    }
  }
  void badSpecs() {
    QFETCH(QString, spec);
    auto parsed = backends::parseGazeSpec(spec.toStdString());
    QVERIFY(!parsed);
    QVERIFY2(QString::fromStdString(parsed.error()).contains(spec), parsed.error().c_str());
    QVERIFY(!QString::fromStdString(parsed.error()).contains('\n'));
  }

  void makesAPupilSource() {
    testing::FakePupil fake;
    auto made = backends::makeGazeSource("pupil:tcp://127.0.0.1:" + std::to_string(fake.remotePort()));
    QVERIFY2(made, made ? "" : made.error().c_str());
    QVERIFY(made.value() != nullptr);
    QVERIFY(QString::fromStdString(made.value()->describe()).contains("screen"));
  }
};

QTEST_GUILESS_MAIN(TstGazeSpec)
#include "tst_gaze_spec.moc"
