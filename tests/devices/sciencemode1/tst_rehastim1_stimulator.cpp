// The RehaStim 1 backend against a fake device on a pseudo-terminal (fake_rehastim1.h). A pty has no
// parity and no modem lines: these tests cover the protocol, the timing and the failure handling, not
// the 8N2 framing or RTS/CTS of a real FTDI port.
#include "devices/sciencemode1/rehastim1_stimulator.h"
#include "tests/devices/sciencemode1/fake_rehastim1.h"
#include "tests/support/stimulator_checks.h"

#include <QtTest>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

using namespace reachstim;
using namespace reachstim::sciencemode1;
using namespace reachstim::sciencemode1::testing;
using Clock = std::chrono::steady_clock;

namespace {

// Functional tests wait generously, so that they hold on a loaded machine; the timing of the default
// 20 ms timeout is what benchmarks/bench_sm1_roundtrip measures.
constexpr int kTestTimeout_ms = 1000;

std::unique_ptr<Rehastim1Stimulator> openOn(const FakeRehastim1& peer, int timeout_ms = kTestTimeout_ms) {
  Rehastim1Options options;
  options.port = peer.path();
  options.ack_timeout_ms = timeout_ms;
  options.init_timeout_ms = 2 * kTestTimeout_ms;
  return support::openOrWarn<Rehastim1Stimulator>(options);
}

const MuscleArray kCharges{10.0, 0.0, 5.0, 63.5};

}  // namespace

class TstRehastim1Stimulator : public QObject {
  Q_OBJECT

 private slots:
  void normalOperation() {
    FakeRehastim1 peer;
    QVERIFY(peer.ok());
    {
      auto stim = openOn(peer);
      QVERIFY(stim);
      QCOMPARE(peer.count(Command::Init), 1);
      QVERIFY(stim->description().find(peer.path()) != std::string::npos);
      for (int i = 0; i < 100; ++i) {
        QVERIFY2(stim->send(kCharges), qPrintable(QString("update %1").arg(i)));
      }
      const AckCounts c = stim->counts();
      QCOMPARE(c.sent, std::uint64_t{101});  // init + 100 updates
      QCOMPARE(c.acked, std::uint64_t{101});
      QCOMPARE(c.nacked, std::uint64_t{0});
      QCOMPARE(c.missing, std::uint64_t{0});
      // Paper 2.3 split, rounded down: 10 uC -> sqrt(10000 * 500 / 127) = 198.4 us, sqrt(10000 * 127 / 500)
      // = 50.4 mA; 5 uC -> 140.3 us, 35.6 mA; 63.5 uC -> 500 us, 127 mA -> 126 mA.
      const std::vector<Frame> frames = peer.frames();
      QCOMPARE(int(frames.size()), 101);
      const Frame& last = frames.back();
      QCOMPARE(last.command, Command::Update);
      QVERIFY(last.valid);
      QCOMPARE(int(last.pulses.size()), 4);
      QCOMPARE(last.pulses[0].pulse_width_us, 198);
      QCOMPARE(last.pulses[0].current_mA, 50);
      QCOMPARE(last.pulses[1].pulse_width_us, 0);
      QCOMPARE(last.pulses[2].pulse_width_us, 140);
      QCOMPARE(last.pulses[2].current_mA, 34);
      QCOMPARE(last.pulses[3].pulse_width_us, 500);
      QCOMPARE(last.pulses[3].current_mA, 126);
      QCOMPARE(stim->lastSent()[index(Muscle::Biceps)].pulse_width_us, 198);
    }
    // Closing sends Stop.
    const std::vector<Frame> frames = peer.frames();
    QCOMPARE(frames.back().command, Command::Stop);
    QCOMPARE(peer.malformed(), 0);
    QCOMPARE(peer.updatesWhileStopped(), 0);
  }

  void openFailsClearly() {
    Rehastim1Options options;
    options.port = "/dev/does-not-exist-sm1";
    auto missing = Rehastim1Stimulator::open(options);
    QVERIFY(!missing.ok());
    QVERIFY2(missing.error().find("/dev/does-not-exist-sm1") != std::string::npos, missing.error().c_str());

    FakeRehastim1 peer;
    peer.setScript([](Command c, int) { return c == Command::Init ? Reply::Silent : Reply::Ack; });
    options.port = peer.path();
    auto silent = Rehastim1Stimulator::open(options);
    QVERIFY(!silent.ok());
    QVERIFY2(silent.error().find("did not acknowledge") != std::string::npos, silent.error().c_str());
  }

  void negativeAck() {
    FakeRehastim1 peer;
    peer.setScript(
        [](Command c, int n) { return c == Command::Update && n == 2 ? Reply::Nack : Reply::Ack; });
    auto stim = openOn(peer);
    QVERIFY(stim);
    QVERIFY(stim->send(kCharges));
    QVERIFY(stim->send(kCharges));
    QVERIFY(!stim->send(kCharges));
    QCOMPARE(stim->counts().nacked, std::uint64_t{1});
    // The device may still repeat the last pulses: Stop follows, and the next update re-initialises.
    QTRY_COMPARE(peer.count(Command::Stop), 1);
    QVERIFY(stim->send(kCharges));
    QCOMPARE(peer.count(Command::Init), 2);
    QCOMPARE(peer.updatesWhileStopped(), 0);
  }

  void missingAckWithinTheTimeout() {
    FakeRehastim1 peer;
    peer.setScript(
        [](Command c, int n) { return c == Command::Update && n == 1 ? Reply::Silent : Reply::Ack; });
    constexpr int kTimeout_ms = 100;
    auto stim = openOn(peer, kTimeout_ms);
    QVERIFY(stim);
    QVERIFY(stim->send(kCharges));
    const auto t0 = Clock::now();
    QVERIFY(!stim->send(kCharges));
    const auto waited = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - t0);
    QVERIFY2(waited.count() >= kTimeout_ms - 1, qPrintable(QString::number(waited.count())));
    QVERIFY2(waited.count() < kTimeout_ms + 500, qPrintable(QString::number(waited.count())));
    QTRY_COMPARE(stim->counts().missing, std::uint64_t{1});
    QTRY_COMPARE(peer.count(Command::Stop), 1);
    QVERIFY(stim->send(kCharges));  // the device answers again
  }

  void slowPeerLateAckIsNotTheNextOne() {
    FakeRehastim1 peer;
    peer.setLateDelay(std::chrono::milliseconds(kTestTimeout_ms + 200));
    peer.setScript([](Command c, int n) {
      if (c == Command::Update && n == 0) {
        return Reply::Late;
      }
      return c == Command::Update && n == 1 ? Reply::Nack : Reply::Ack;
    });
    auto stim = openOn(peer);
    QVERIFY(stim);
    QVERIFY(!stim->send(kCharges));  // counted as missing
    QTRY_COMPARE(peer.lateWritten(), 1);
    // The late positive ack of update 0 is on the line; update 1 is refused by the device and must read so.
    QVERIFY(!stim->send(kCharges));
    const AckCounts c = stim->counts();
    QCOMPARE(c.missing, std::uint64_t{1});
    QCOMPARE(c.nacked, std::uint64_t{1});
    QVERIFY(c.stray >= 1);
    QVERIFY(stim->send(kCharges));
  }

  void garbageOnTheLine() {
    FakeRehastim1 peer;
    peer.setScript([](Command c, int n) {
      if (c == Command::Update && n == 0) {
        return Reply::GarbageThenAck;
      }
      return c == Command::Update && n == 1 ? Reply::GarbageOnly : Reply::Ack;
    });
    auto stim = openOn(peer);
    QVERIFY(stim);
    QVERIFY(stim->send(kCharges));   // garbage before the ack is skipped
    QVERIFY(!stim->send(kCharges));  // garbage instead of an ack is no ack
    QCOMPARE(stim->counts().stray, std::uint64_t{6});
    QTRY_COMPARE(peer.count(Command::Stop), 1);  // the miss is followed by Stop
    QTRY_VERIFY(support::settled(stim->counts()));
    peer.inject({0x41, 0x41, 0x13});  // unsolicited bytes, even ack-shaped ones, answer nothing sent later
    QTRY_VERIFY2(stim->counts().stray >= 9, qPrintable(QString("stray %1").arg(stim->counts().stray)));
    peer.setScript([](Command, int) { return Reply::Silent; });
    peer.inject({0x41});
    QVERIFY(!stim->send(kCharges));
    QTRY_VERIFY(support::settled(stim->counts()));  // once the Stop after the miss has had its own timeout
  }

  void invalidChargesAreRefusedBeforeEncoding() {
    FakeRehastim1 peer;
    Rehastim1Options options;
    options.port = peer.path();
    options.ack_timeout_ms = kTestTimeout_ms;
    options.init_timeout_ms = 2 * kTestTimeout_ms;
    options.max_charge_uC = {20.0, 20.0, 20.0, 20.0};
    auto opened = Rehastim1Stimulator::open(options);
    QVERIFY(opened.ok());
    auto& stim = *opened.value();
    QVERIFY(!stim.send({std::nan(""), 0.0, 0.0, 0.0}));
    QVERIFY(!stim.send({0.0, 25.0, 0.0, 0.0}));
    QVERIFY(!stim.send({0.0, 0.0, -1.0, 0.0}));
    QCOMPARE(stim.counts().refused, std::uint64_t{3});
    QVERIFY2(stim.description().find("deltoid_post") != std::string::npos, stim.description().c_str());
    QCOMPARE(peer.count(Command::Update), 0);  // nothing invalid reached the wire
    QTRY_VERIFY(peer.count(Command::Stop) >= 1);
    QVERIFY(stim.send({20.0, 0.0, 0.0, 0.0}));
  }

  void peerVanishes() {
    FakeRehastim1 peer;
    auto stim = openOn(peer);
    QVERIFY(stim);
    for (int i = 0; i < 10; ++i) {
      QVERIFY(stim->send(kCharges));
    }
    peer.vanish();
    QVERIFY(!stim->send(kCharges));
    support::checkGone(stim, kCharges);
  }

  void stopAllFromAnotherThread() {
    FakeRehastim1 peer;
    auto stim = openOn(peer);
    QVERIFY(stim);
    const int acked = support::sendWhileStopping(*stim, std::chrono::milliseconds(3), 50,
                                                 [&](int) { return stim->send(kCharges); });
    QTRY_VERIFY(support::settled(stim->counts()));
    QTRY_VERIFY(peer.count(Command::Stop) >= 1);
    QCOMPARE(peer.malformed(), 0);            // no torn or interleaved command
    QCOMPARE(peer.updatesWhileStopped(), 0);  // every update after a Stop came after a new init
    QVERIFY(acked > 0);
  }
};

QTEST_GUILESS_MAIN(TstRehastim1Stimulator)
#include "tst_rehastim1_stimulator.moc"
