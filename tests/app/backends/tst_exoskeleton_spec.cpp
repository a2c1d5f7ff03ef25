// BackendOptions::exoskeleton: `exoboard:PORT[@BAUD]` replaces the backend's exoskeleton by the board
// host; bad specs come back as errors that name the spec; an empty spec leaves the bundle alone.

#include "app/backends/backend_factory.h"
#include "devices/exo_board/exoboard_board.h"
#include "tests/support/board_on_pty.h"

#include <QtTest>

using namespace reachstim;

namespace {

class StillArm : public exoboard::BoardHardware {
 public:
  exoboard::EncoderReading readEncoders() override { return {{0.5, 0.25, 1.0}, {}}; }
  void driveBrakes(const BrakeArray&) override {}
};

std::string errorOf(const std::string& spec) {
  backends::BackendOptions options;
  options.exoskeleton = spec;
  auto made = backends::makeBackends(options);
  return made ? std::string() : made.error();
}

// The same device object behind both interfaces (the virtual patient is all devices at once).
bool sameDevice(Exoskeleton* exoskeleton, Stimulator* stimulator) {
  return dynamic_cast<void*>(exoskeleton) == dynamic_cast<void*>(stimulator);
}

bool mentions(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

class TestExoskeletonSpec : public QObject {
  Q_OBJECT

 private slots:
  void emptySpecKeepsTheBackendsExoskeleton() {
    auto made = backends::makeBackends(backends::BackendOptions{});
    QVERIFY2(made, made ? "" : made.error().c_str());
    QVERIFY(sameDevice(made->exoskeleton, made->stimulator));
    QVERIFY(!mentions(made->description, "exoskeleton board"));
    QVERIFY(made->hands != nullptr);  // the virtual patient's own hands stay
    QCOMPARE(made->reporters[1]().name, std::string("virtual patient"));
  }

  void badSpecsAreClearErrors() {
    QVERIFY2(mentions(errorOf("exo:/dev/ttyACM0"), "unknown exoskeleton 'exo:/dev/ttyACM0'"),
             errorOf("exo:/dev/ttyACM0").c_str());
    QVERIFY(mentions(errorOf("exo:/dev/ttyACM0"), "exoboard:PORT"));
    QVERIFY(mentions(errorOf("exoboard:"), "no serial port"));
    QVERIFY(mentions(errorOf("exoboard:/dev/ttyACM0@fast"), "baud rate 'fast'"));
    QVERIFY(mentions(errorOf("exoboard:/dev/ttyACM0@0"), "baud rate '0'"));
    QVERIFY(mentions(errorOf("exoboard:/dev/no-such-exoboard"), "/dev/no-such-exoboard"));
  }

  void exoboardReplacesTheExoskeleton() {
    StillArm arm;
    support::BoardOnPty board(arm);
    if (!board.ok()) {
      QFAIL("no pseudo-terminal available (openpty failed): these tests are the proof of the backend");
    }
    {
      backends::BackendOptions options;
      options.exoskeleton = "exoboard:" + board.path() + "@460800";
      auto made = backends::makeBackends(options);
      QVERIFY2(made, made ? "" : made.error().c_str());
      QVERIFY(made->complete());
      QVERIFY2(mentions(made->description, "; exoskeleton: exoskeleton board on /dev/"),
               made->description.c_str());
      // The virtual patient still stimulates and tracks; the encoders are the board's.
      QVERIFY(!sameDevice(made->exoskeleton, made->stimulator));
      QVERIFY(QTest::qWaitFor([&] { return made->exoskeleton->read().valid; }, 1000));
      QCOMPARE(made->exoskeleton->read().angles[1], 0.25);
      // The simulated hands would move the virtual arm: gone. The header's report names board and port.
      QVERIFY(made->hands == nullptr);
      const auto& reporter = made->reporters[static_cast<std::size_t>(bedside::DeviceRole::Exoskeleton)];
      QVERIFY(reporter);
      const bedside::DeviceReport report = reporter();
      QCOMPARE(report.name, std::string("exoskeleton board"));
      QCOMPARE(report.port, board.path());
      QVERIFY(report.connected);
      QVERIFY2(mentions(report.detail, "exoskeleton board on /dev/"), report.detail.c_str());
    }
  }
};

QTEST_GUILESS_MAIN(TestExoskeletonSpec)
#include "tst_exoskeleton_spec.moc"
