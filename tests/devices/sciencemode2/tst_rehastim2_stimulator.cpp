// The RehaStim 2 backend against a fake device on a pseudo-terminal (fake_rehastim2.h). A pty has no
// parity and no modem lines: these tests cover the protocol, the timing rules and the failure handling,
// not the 8E1 framing of a real FTDI port.
#include "devices/sciencemode2/rehastim2_stimulator.h"
#include "tests/devices/sciencemode2/fake_rehastim2.h"
#include "tests/support/stimulator_checks.h"

#include <QtTest>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

using namespace reachstim;
using namespace reachstim::sciencemode2;
using namespace reachstim::sciencemode2::testing;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

namespace {

// Command ids as the fake sees them.
constexpr std::uint8_t kInitAck = 2, kWatchdog = 4, kInitList = 30, kUpdate = 32, kStop = 34;

// Functional tests allow generous acknowledgement times so that they hold on a loaded machine; the
// tests of the timeout itself use shorter ones against a fake that answers much later still.
constexpr int kTestTimeout_ms = 1000;
// The fake repeats its Init faster than the device's 500 ms, to keep the tests short.
constexpr milliseconds kFastInit{40};

Rehastim2Options optionsFor(const FakeRehastim2& peer, int timeout_ms = kTestTimeout_ms) {
  Rehastim2Options options;
  options.port = peer.path();
  options.ack_timeout_ms = timeout_ms;
  options.device_silence_ms = std::max(1000, 3 * timeout_ms);
  return options;
}

std::unique_ptr<Rehastim2Stimulator> openWith(const Rehastim2Options& options) {
  return support::openOrWarn<Rehastim2Stimulator>(options);
}

std::unique_ptr<Rehastim2Stimulator> openOn(const FakeRehastim2& peer, int timeout_ms = kTestTimeout_ms) {
  return openWith(optionsFor(peer, timeout_ms));
}

const MuscleArray kCharges{10.0, 0.0, 5.0, 63.5};

}  // namespace

class TstRehastim2Stimulator : public QObject {
  Q_OBJECT

 private slots:
  void normalOperation() {
    FakeRehastim2 peer(kFastInit);
    QVERIFY(peer.ok());
    {
      auto stim = openOn(peer);
      QVERIFY(stim);
      QVERIFY(peer.connected());
      QCOMPARE(peer.count(kInitList), 1);
      QVERIFY(stim->description().find(peer.path()) != std::string::npos);
      for (int i = 0; i < 20; ++i) {
        QVERIFY2(stim->send(kCharges), qPrintable(QString("update %1").arg(i)));
        QTRY_COMPARE(stim->counts().acked, std::uint64_t(2 + i));  // the list's init, then each update
      }
      const Sm2Counts c = stim->counts();
      QCOMPARE(c.sent, std::uint64_t{21});
      QCOMPARE(c.nacked + c.missing + c.late + c.stray + c.bad_frames, std::uint64_t{0});
      // Paper 2.3 split, rounded down: 10 uC -> 198 us, 50 mA; 5 uC -> 140 us, 35.6 -> 34 mA; 63.5 uC ->
      // 500 us, 127 -> 126 mA; channel order = muscle order.
      const auto pulses = peer.lastPulses();
      QCOMPARE(int(pulses.size()), 4);
      QCOMPARE(pulses[0], (std::array<int, 3>{0, 198, 50}));
      QCOMPARE(pulses[1], (std::array<int, 3>{0, 0, 0}));
      QCOMPARE(pulses[2], (std::array<int, 3>{0, 140, 34}));
      QCOMPARE(pulses[3], (std::array<int, 3>{0, 500, 126}));
      QCOMPARE(stim->lastSent()[index(Muscle::DeltoidMedial)].current_mA, 126);
      QVERIFY(peer.stimulating());
      // Packet numbers count up per command; every answer matched its own.
      const auto packets = peer.packets();
      int previous = -1;
      for (const ReceivedPacket& p : packets) {
        if (p.command == kInitList || p.command == kUpdate) {
          QVERIFY(int(p.number) > previous);
          previous = p.number;
        }
      }
    }
    // Closing sends Stop and the device stops.
    QCOMPARE(peer.packets().back().command, kStop);
    QTRY_VERIFY(!peer.stimulating());
    QCOMPARE(peer.malformed(), 0);
    QCOMPARE(peer.updatesRefusedWrongMode(), 0);
  }

  void handshakeAnswersTheDevicesInit() {
    FakeRehastim2 peer;  // the device's own 500 ms repetition
    auto stim = openOn(peer);
    QVERIFY(stim);
    // InitAck repeats the packet number of the device's Init, result 0, and nothing came before it.
    const auto packets = peer.packets();
    QVERIFY(!packets.empty());
    QCOMPARE(packets.front().command, kInitAck);
    QCOMPARE(int(packets.front().number), peer.lastInitNumber());
    QCOMPARE(packets.front().data, std::vector<std::uint8_t>{0});
    QCOMPARE(stim->counts().device_inits, std::uint64_t{1});
  }

  void openFailsClearly() {
    Rehastim2Options options;
    options.port = "/dev/does-not-exist-sm2";
    auto missing = Rehastim2Stimulator::open(options);
    QVERIFY(!missing.ok());
    QVERIFY2(missing.error().find("/dev/does-not-exist-sm2") != std::string::npos, missing.error().c_str());

    FakeRehastim2 mute(kFastInit);
    mute.setSendsInit(false);
    options = optionsFor(mute);
    options.init_timeout_ms = 300;
    auto silent = Rehastim2Stimulator::open(options);
    QVERIFY(!silent.ok());
    QVERIFY2(silent.error().find("no Init") != std::string::npos, silent.error().c_str());

    FakeRehastim2 refusing(kFastInit);
    refusing.setScript([](std::uint8_t c, int) { return c == kInitList ? Reply::Nack : Reply::Ack; });
    auto refused = Rehastim2Stimulator::open(optionsFor(refusing));
    QVERIFY(!refused.ok());
    QVERIFY2(refused.error().find("refused the channel list") != std::string::npos, refused.error().c_str());
  }

  void negativeAck() {
    FakeRehastim2 peer(kFastInit);
    peer.setScript([](std::uint8_t c, int n) { return c == kUpdate && n == 2 ? Reply::Nack : Reply::Ack; });
    auto stim = openOn(peer);
    QVERIFY(stim);
    for (int i = 0; i < 3; ++i) {
      const bool sent = stim->send(kCharges);
      const auto c = stim->counts();
      QString received;
      for (const ReceivedPacket& p : peer.packets()) {
        received += QString(" %1").arg(int(p.command));
      }
      QVERIFY2(sent,
               qPrintable(QString("update %1: sent %2 acked %3 nacked %4 missing %5; the device received%6")
                              .arg(i)
                              .arg(c.sent)
                              .arg(c.acked)
                              .arg(c.nacked)
                              .arg(c.missing)
                              .arg(received)));
      QTRY_VERIFY(support::settled(stim->counts()) && peer.count(kUpdate) == i + 1);
    }
    QCOMPARE(stim->counts().nacked, std::uint64_t{1});
    // The device may still repeat the last pulses it took: Stop follows at once.
    QTRY_COMPARE(peer.count(kStop), 1);
    QVERIFY(!stim->send(kCharges));  // the refusal is reported ...
    // ... until the list is initialised again and an update is acknowledged.
    QTRY_COMPARE(peer.count(kInitList), 2);
    QTRY_VERIFY(stim->send(kCharges));
    QCOMPARE(peer.updatesRefusedWrongMode(), 0);
  }

  void slowPeerAckAfterTheTimeout() {
    FakeRehastim2 peer(kFastInit);
    constexpr int kTimeout_ms = 200;
    peer.setLateDelay(milliseconds(4 * kTimeout_ms));
    peer.setScript([](std::uint8_t c, int n) { return c == kUpdate && n == 1 ? Reply::Late : Reply::Ack; });
    auto stim = openOn(peer, kTimeout_ms);
    QVERIFY(stim);
    QVERIFY(stim->send(kCharges));
    QTRY_COMPARE(stim->counts().acked, std::uint64_t{2});
    const auto t0 = Clock::now();
    QVERIFY(stim->send(kCharges));
    QTRY_COMPARE(stim->counts().missing, std::uint64_t{1});
    const auto waited = std::chrono::duration_cast<milliseconds>(Clock::now() - t0).count();
    QVERIFY2(waited >= kTimeout_ms - 1, qPrintable(QString::number(waited)));
    QTRY_COMPARE(peer.count(kStop), 1);
    QVERIFY(!stim->send(kCharges));
    // The late answer carries the old packet number: counted late, never taken for a newer command's.
    QTRY_COMPARE(stim->counts().late, std::uint64_t{1});
    QCOMPARE(stim->counts().acked + stim->counts().missing + stim->counts().nacked, stim->counts().sent);
    QTRY_VERIFY(stim->send(kCharges));
  }

  void lostAcksEndInADisconnect() {
    FakeRehastim2 peer(kFastInit);
    auto options = optionsFor(peer, 150);
    options.device_silence_ms = 600;
    auto stim = openWith(options);
    QVERIFY(stim);
    // From now on the device answers nothing (a cable that still looks open, or silent EOF).
    peer.setScript([](std::uint8_t, int) { return Reply::Silent; });
    QVERIFY(stim->send(kCharges));
    QTRY_VERIFY(stim->counts().missing >= 1);
    QVERIFY(!stim->send(kCharges));
    QTRY_VERIFY(!stim->connected());
    QVERIFY2(stim->description().find("stopped answering") != std::string::npos, stim->description().c_str());
    QVERIFY(!stim->send(kCharges));
  }

  void garbageTruncatedAndBitFlippedInput() {
    FakeRehastim2 peer(kFastInit);
    peer.setScript([](std::uint8_t c, int n) {
      if (c != kUpdate) {
        return Reply::Ack;
      }
      return n == 0   ? Reply::GarbageThenAck
             : n == 1 ? Reply::Truncated
             : n == 2 ? Reply::BitFlipped
                      : Reply::Ack;
    });
    auto stim = openOn(peer, 200);
    QVERIFY(stim);
    QVERIFY(stim->send(kCharges));  // garbage before the answer is skipped
    QTRY_COMPARE(stim->counts().acked, std::uint64_t{2});
    QVERIFY(stim->counts().garbage >= 5);
    QVERIFY(stim->send(kCharges));  // half an answer is no answer
    QTRY_COMPARE(stim->counts().missing, std::uint64_t{1});
    QTRY_VERIFY(support::settled(stim->counts()));
    QVERIFY(!stim->send(kCharges));  // re-initialises; this update's answer has a flipped bit
    QTRY_COMPARE(stim->counts().missing, std::uint64_t{2});
    QVERIFY(stim->counts().bad_frames >= 2);            // the torn frame and the flipped one
    QCOMPARE(stim->counts().nacked, std::uint64_t{0});  // neither was read as anything
    QTRY_VERIFY(stim->send(kCharges));
    // Unsolicited garbage, even frame-shaped, changes nothing.
    peer.inject({0xF0, 0x81, 0x00, 0x81, 0x57, 0x05, 0x21, 0x0F, 0x42, 0x0F, 0x81});
    QTRY_VERIFY(stim->counts().bad_frames >= 3);
    QVERIFY(stim->connected());
    QTRY_VERIFY(stim->send(kCharges));
    QCOMPARE(peer.malformed(), 0);
  }

  void keepAliveHoldsTheWatchdogInIdle() {
    FakeRehastim2 peer(kFastInit);
    auto stim = openOn(peer);
    QVERIFY(stim);
    QVERIFY(stim->send(kCharges));
    QTRY_VERIFY(peer.stimulating());
    QTest::qWait(2600);  // more than twice the device's 1.2 s, with no update from the tick
    QCOMPARE(peer.watchdogExpiries(), 0);
    QVERIFY(peer.count(kWatchdog) >= 2);
    QVERIFY(stim->counts().watchdogs >= 2);
    QVERIFY(!stim->faulted());
    QVERIFY(stim->send(kCharges));
  }

  void watchdogExpiryIsASafetyStop() {
    FakeRehastim2 peer(kFastInit);
    auto options = optionsFor(peer);
    options.keepalive_ms = 60000;  // a host that forgets its keep-alive
    auto stim = openWith(options);
    QVERIFY(stim);
    QVERIFY(stim->send(kCharges));
    QTRY_VERIFY(peer.stimulating());
    // 1.2 s without a packet: the device stops and sends Init again, which the backend answers.
    QTRY_VERIFY_WITH_TIMEOUT(peer.watchdogExpiries() == 1, 5000);
    QVERIFY(!peer.stimulating());
    QTRY_VERIFY(stim->faulted());
    QTRY_VERIFY(peer.connected());
    QVERIFY(!stim->send(kCharges));
    QVERIFY2(stim->description().find("watchdog expired") != std::string::npos, stim->description().c_str());
    QVERIFY2(stim->description().find("stopped stimulating") != std::string::npos,
             stim->description().c_str());
    QTest::qWait(100);
    QCOMPARE(peer.updatesRefusedWrongMode(), 0);  // nothing more was sent to stimulate
  }

  void stimulationErrorIsReportedInWords_data() {
    QTest::addColumn<int>("code");
    QTest::addColumn<QString>("message");
    QTest::newRow("emergency switch") << -1 << "RehaStim 2: emergency switch pressed or not connected";
    QTest::newRow("electrode") << -2 << "RehaStim 2: electrode error on a channel — check the electrodes";
    QTest::newRow("module") << -3 << "RehaStim 2: stimulation module error";
  }
  void stimulationErrorIsReportedInWords() {
    QFETCH(int, code);
    QFETCH(QString, message);
    FakeRehastim2 peer(kFastInit);
    auto stim = openOn(peer);
    QVERIFY(stim);
    QVERIFY(stim->send(kCharges));
    QTRY_VERIFY(peer.stimulating());
    peer.stimulationError(code);
    QTRY_VERIFY(stim->faulted());
    QVERIFY2(QString::fromStdString(stim->description()).startsWith(message), stim->description().c_str());
    const int updates = peer.count(kUpdate);
    for (int i = 0; i < 5; ++i) {
      QVERIFY(!stim->send(kCharges));  // from then on
    }
    QTest::qWait(100);
    QCOMPARE(peer.count(kUpdate), updates);
    QVERIFY(stim->connected());
  }

  void invalidChargesAreRefusedBeforeEncoding() {
    FakeRehastim2 peer(kFastInit);
    auto options = optionsFor(peer);
    options.max_charge_uC = {20.0, 20.0, 20.0, 20.0};
    auto stim = openWith(options);
    QVERIFY(stim);
    QVERIFY(!stim->send({std::nan(""), 0.0, 0.0, 0.0}));
    QVERIFY(!stim->send({0.0, 25.0, 0.0, 0.0}));
    QVERIFY(!stim->send({0.0, 0.0, -1.0, 0.0}));
    QVERIFY(!stim->send({0.0, 0.0, 0.0, 63.6}));
    QCOMPARE(stim->counts().refused, std::uint64_t{4});
    QVERIFY2(stim->description().find("deltoid_med") != std::string::npos, stim->description().c_str());
    QTRY_VERIFY(peer.count(kStop) >= 1);
    QCOMPARE(peer.count(kUpdate), 0);  // nothing invalid reached the wire
    QVERIFY(stim->send({20.0, 0.0, 0.0, 0.0}));
    QTRY_COMPARE(peer.count(kUpdate), 1);
  }

  void peerVanishes() {
    FakeRehastim2 peer(kFastInit);
    auto stim = openOn(peer);
    QVERIFY(stim);
    QVERIFY(stim->send(kCharges));
    QTRY_VERIFY(support::settled(stim->counts()));
    peer.vanish();
    support::checkGone(stim, kCharges);
  }

  void stopAllFromAnotherThread() {
    FakeRehastim2 peer(kFastInit);
    auto stim = openOn(peer);
    QVERIFY(stim);
    support::sendWhileStopping(*stim, milliseconds(7), 60, [&](int) {
      stim->send(kCharges);
      std::this_thread::sleep_for(milliseconds(3));
      return true;
    });
    QTRY_VERIFY(support::settled(stim->counts()));
    QVERIFY(peer.count(kStop) >= 1);
    QCOMPARE(peer.malformed(), 0);                // no torn or interleaved packet
    QCOMPARE(peer.updatesRefusedWrongMode(), 0);  // every update after a Stop came after a new init
    QVERIFY(peer.count(kUpdate) > 0);
    stim->stopAll();
    QTRY_VERIFY(!peer.stimulating());
  }
};

QTEST_GUILESS_MAIN(TstRehastim2Stimulator)
#include "tst_rehastim2_stimulator.moc"
