// --stimulator SPEC: parsing, the errors, and makeBackends() putting a RehaStim 1 or 2 (on a fake device
// on a pseudo-terminal) in place of the virtual patient's stimulator.
#include "app/backends/backend_factory.h"
#include "app/backends/stimulator_spec.h"
#include "tests/devices/sciencemode1/fake_rehastim1.h"
#include "tests/devices/sciencemode2/fake_rehastim2.h"
#include "tests/devices/sciencemode4/fake_rehamove3.h"

#include <QtTest>

using namespace reachstim;
using namespace reachstim::backends;

class TstStimulatorSpec : public QObject {
  Q_OBJECT

 private slots:
  void parsesRehastim1() {
    auto spec = parseStimulatorSpec("rehastim1:/dev/ttyUSB0");
    QVERIFY(spec.ok());
    QCOMPARE(spec->kind, std::string("rehastim1"));
    QCOMPARE(spec->port, std::string("/dev/ttyUSB0"));
    QCOMPARE(knownStimulators(),
             (std::vector<std::string>{"rehastim1:PORT", "rehastim2:PORT", "rehamove3:PORT"}));
    QCOMPARE(parseStimulatorSpec("rehamove3:/dev/ttyACM0")->kind, std::string("rehamove3"));
  }

  void parsesRehastim2() {
    auto spec = parseStimulatorSpec("rehastim2:/dev/serial/by-id/usb-FTDI-if00");
    QVERIFY(spec.ok());
    QCOMPARE(spec->kind, std::string("rehastim2"));
    QCOMPARE(spec->port, std::string("/dev/serial/by-id/usb-FTDI-if00"));
    auto empty = parseStimulatorSpec("rehastim2:");
    QVERIFY(!empty.ok());
    QVERIFY2(empty.error().find("no serial port (e.g. rehastim2:") != std::string::npos,
             empty.error().c_str());
  }

  void refusesBadSpecs() {
    auto unknown = parseStimulatorSpec("pulsar:/dev/ttyUSB0");
    QVERIFY(!unknown.ok());
    QVERIFY2(unknown.error().find("unknown stimulator 'pulsar:/dev/ttyUSB0'") != std::string::npos &&
                 unknown.error().find("rehastim1:PORT") != std::string::npos,
             unknown.error().c_str());
    for (const char* spec : {"rehastim1:", "rehastim1"}) {
      auto empty = parseStimulatorSpec(spec);
      QVERIFY(!empty.ok());
      QVERIFY2(empty.error().find("no serial port") != std::string::npos, empty.error().c_str());
    }
    auto typo = parseStimulatorSpec("rehamove4:/dev/ttyUSB0");
    QVERIFY(!typo.ok());
    QVERIFY2(typo.error().find("unknown stimulator") != std::string::npos, typo.error().c_str());
  }

  void makeBackendsReplacesTheStimulator() {
    sciencemode1::testing::FakeRehastim1 peer;
    QVERIFY(peer.ok());
    BackendOptions options;
    options.stimulator = "rehastim1:" + peer.path();
    auto made = makeBackends(options);
    QVERIFY2(made.ok(), made.ok() ? "" : made.error().c_str());
    QVERIFY(made->complete());
    QVERIFY(made->stimulator->description().find(peer.path()) != std::string::npos);
    QVERIFY(made->description.find("RehaStim 1") != std::string::npos);
    QVERIFY(made->cues == nullptr);   // the virtual patient no longer sees the charges
    QVERIFY(made->clock != nullptr);  // the rest is still the virtual patient
    QVERIFY(made->stimulator->send({1.0, 0.0, 0.0, 0.0}));
    QCOMPARE(peer.count(sciencemode1::Command::Update), 1);
  }

  void makeBackendsTakesARehamove3() {
    sciencemode4::testing::FakeRehamove3 peer;
    BackendOptions options;
    options.stimulator = "rehamove3:" + peer.path();
    auto made = makeBackends(options);
    QVERIFY2(made.ok(), made.ok() ? "" : made.error().c_str());
    QVERIFY(made->description.find("RehaMove 3") != std::string::npos);
    QVERIFY(made->stimulator->send({1.0, 0.0, 0.0, 0.0}));
    QCOMPARE(peer.count(sciencemode4::Command::MlUpdate), 1);
  }

  void makeBackendsPutsARehastim2InPlace() {
    sciencemode2::testing::FakeRehastim2 peer(std::chrono::milliseconds(40));
    QVERIFY(peer.ok());
    BackendOptions options;
    options.stimulator = "rehastim2:" + peer.path();
    auto made = makeBackends(options);
    QVERIFY2(made.ok(), made.ok() ? "" : made.error().c_str());
    QVERIFY(made->description.find("RehaStim 2") != std::string::npos);
    QVERIFY(made->cues == nullptr);
    QVERIFY(made->stimulator->send({1.0, 0.0, 0.0, 0.0}));
    QTRY_COMPARE(peer.count(32), 1);  // StartChannelListMode
    options.stimulator = "rehastim2:/dev/does-not-exist-sm2";
    auto bad = makeBackends(options);
    QVERIFY(!bad.ok());
    QVERIFY2(bad.error().find("RehaStim 2") != std::string::npos, bad.error().c_str());
  }

  void makeBackendsReportsABadStimulator() {
    BackendOptions options;
    options.stimulator = "rehastim1:/dev/does-not-exist-sm1";
    auto made = makeBackends(options);
    QVERIFY(!made.ok());
    QVERIFY2(made.error().find("/dev/does-not-exist-sm1") != std::string::npos, made.error().c_str());
    options.stimulator = "nonsense";
    QVERIFY(!makeBackends(options).ok());
    options.stimulator.clear();  // the backend's own
    auto own = makeBackends(options);
    QVERIFY(own.ok());
    QVERIFY(own->cues != nullptr);
  }
};

QTEST_GUILESS_MAIN(TstStimulatorSpec)
#include "tst_stimulator_spec.moc"
