// The RehaMove 3 backend against a fake device on a pseudo-terminal (fake_rehamove3.h). A pty has no
// parity and no modem lines: these tests cover the protocol, the timing and the failure handling, not the
// 8N2 framing, the 3 Mbaud rate or RTS/CTS of a real FTDI port.
#include "devices/sciencemode4/rehamove3_stimulator.h"
#include "tests/devices/sciencemode4/fake_rehamove3.h"
#include "tests/support/stimulator_checks.h"

#include <QtTest>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

using namespace reachstim;
using namespace reachstim::sciencemode4;
using namespace reachstim::sciencemode4::testing;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kTestTimeout_ms = 1000;  // generous, for a loaded machine

std::unique_ptr<Rehamove3Stimulator> openOn(const FakeRehamove3& peer, int timeout_ms = kTestTimeout_ms,
                                            int keepalive_ms = kDefaultKeepalive_ms) {
  Rehamove3Options options;
  options.port = peer.path();
  options.ack_timeout_ms = timeout_ms;
  options.init_timeout_ms = 2 * kTestTimeout_ms;
  options.keepalive_ms = keepalive_ms;
  return support::openOrWarn<Rehamove3Stimulator>(options);
}

const MuscleArray kCharges{10.0, 0.0, 5.0, 63.5};

FakeRehamove3::Script refuseNth(Command command, int nth, Reply reply, std::uint8_t result = 2) {
  return [=](Command c, int n) {
    return c == command && n == nth ? FakeRehamove3::Answer{reply, result} : FakeRehamove3::Answer{};
  };
}

}  // namespace

class TstRehamove3Stimulator : public QObject {
  Q_OBJECT

 private slots:
  void normalOperation() {
    FakeRehamove3 peer;
    QVERIFY(peer.ok());
    {
      auto stim = openOn(peer);
      QVERIFY(stim);
      QCOMPARE(peer.count(Command::MlInit), 1);
      QVERIFY(stim->description().find(peer.path()) != std::string::npos);
      // 70 different charges: one update each, packet numbers wrap at 64; then the same charge 20 times.
      for (int i = 0; i < 70; ++i) {
        QVERIFY2(stim->send({0.1 * i, 0.0, 0.0, 0.0}), qPrintable(QString("update %1").arg(i)));
      }
      for (int i = 0; i < 20; ++i) {
        QVERIFY(stim->send(kCharges));
      }
      const AckCounts c = stim->counts();
      // 0 and 0.1 uC are both no pulse (19.8 us < 20 us): 69 updates for the ramp, 1 for kCharges.
      QCOMPARE(c.updates, std::uint64_t{70});
      QCOMPARE(c.acked, c.sent);
      QCOMPARE(c.missing + c.nacked, std::uint64_t{0});
      const std::vector<Received> got = peer.received();
      QCOMPARE(got[0].packet_number, 0);
      QCOMPARE(got[64].packet_number, 0);  // mod 64
      QCOMPARE(got[70].packet_number, 6);
      // Paper 2.3, rounded down to 1 us and 0.5 mA: 10 uC -> 198 us, 50.0 mA; 5 uC -> 140 us, 35.5 mA;
      // 63.5 uC -> 500 us, 127 mA. Biphasic: +I, 100 us at 0, -I; every 40 ms; channel 2 off.
      const Received& last = got.back();
      QCOMPARE(last.command, Command::MlUpdate);
      QCOMPARE(int(last.channels.size()), 3);
      QCOMPARE(last.channels[0].first, 1);
      QCOMPARE(last.channels[1].first, 3);
      QCOMPARE(last.channels[2].first, 4);
      QCOMPARE(last.periods_ms[0], 40.0);
      const std::vector<Point>& biceps = last.channels[0].second;
      QCOMPARE(int(biceps.size()), 3);
      QCOMPARE(biceps[0].duration_us, 198);
      QCOMPARE(biceps[0].current_mA, 50.0);
      QCOMPARE(biceps[1].duration_us, 100);
      QCOMPARE(biceps[1].current_mA, 0.0);
      QCOMPARE(biceps[2].current_mA, -50.0);
      QCOMPARE(last.channels[1].second[0].current_mA, 35.5);
      QCOMPARE(last.channels[2].second[0].duration_us, 500);
      QCOMPARE(last.channels[2].second[0].current_mA, 127.0);
      QVERIFY(peer.stimulating());
    }
    QCOMPARE(peer.received().back().command, Command::MlStop);  // closing stops
    QCOMPARE(peer.updatesWhileStopped(), 0);
  }

  void keepAliveHoldsTheWatchdog() {
    FakeRehamove3 peer;
    auto stim = openOn(peer);
    QVERIFY(stim);
    const auto t0 = Clock::now();
    while (Clock::now() - t0 < std::chrono::milliseconds(2600)) {
      QVERIFY(stim->send(kCharges));
      std::this_thread::sleep_for(std::chrono::milliseconds(40));
    }
    QCOMPARE(stim->counts().updates, std::uint64_t{1});
    QVERIFY(peer.count(Command::MlGetCurrentData) >= 1);
    QCOMPARE(peer.watchdogExpiries(), 0);
    QVERIFY(peer.stimulating());
  }

  void withoutKeepAliveTheDeviceStops() {
    // The fake's watchdog is real: a host that waits longer than 2 s loses the stimulation.
    FakeRehamove3 peer;
    auto stim = openOn(peer, kTestTimeout_ms, 10000);
    QVERIFY(stim);
    QVERIFY(stim->send(kCharges));
    QTRY_COMPARE_WITH_TIMEOUT(peer.watchdogExpiries(), 1, 4000);
    QCOMPARE(peer.count(Command::MlGetCurrentData), 0);
  }

  void openFailsClearly() {
    Rehamove3Options options;
    options.port = "/dev/does-not-exist-sm4";
    auto missing = Rehamove3Stimulator::open(options);
    QVERIFY(!missing.ok());
    QVERIFY2(missing.error().find("/dev/does-not-exist-sm4") != std::string::npos, missing.error().c_str());
    FakeRehamove3 peer;
    peer.setScript(refuseNth(Command::MlInit, 0, Reply::Silent));
    options.port = peer.path();
    auto silent = Rehamove3Stimulator::open(options);
    QVERIFY(!silent.ok());
    QVERIFY2(silent.error().find("did not acknowledge") != std::string::npos, silent.error().c_str());
  }

  void negativeAck() {
    FakeRehamove3 peer;
    peer.setScript(refuseNth(Command::MlUpdate, 1, Reply::Refuse, 2));  // parameter error
    auto stim = openOn(peer);
    QVERIFY(stim);
    QVERIFY(stim->send(kCharges));
    QVERIFY(!stim->send({1.0, 1.0, 1.0, 1.0}));
    QCOMPARE(stim->counts().nacked, std::uint64_t{1});
    QTRY_COMPARE(peer.count(Command::MlStop), 1);  // the device may run the old pulses: stop
    QVERIFY(stim->send({1.0, 1.0, 1.0, 1.0}));     // initialised again, then the update
    QCOMPARE(peer.count(Command::MlInit), 2);
    QCOMPARE(peer.updatesWhileStopped(), 0);
    QVERIFY(!stim->deviceFault());  // a refused parameter is no safety stop
  }

  void missingAckWithinTheTimeout() {
    FakeRehamove3 peer;
    peer.setScript(refuseNth(Command::MlUpdate, 1, Reply::Silent));
    constexpr int kTimeout_ms = 100;
    auto stim = openOn(peer, kTimeout_ms);
    QVERIFY(stim);
    QVERIFY(stim->send(kCharges));
    const auto t0 = Clock::now();
    QVERIFY(!stim->send({1.0, 0.0, 0.0, 0.0}));
    const auto waited = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - t0).count();
    QVERIFY2(waited >= kTimeout_ms - 1 && waited < kTimeout_ms + 500, qPrintable(QString::number(waited)));
    QTRY_COMPARE(stim->counts().missing, std::uint64_t{1});
    QTRY_COMPARE(peer.count(Command::MlStop), 1);
    QVERIFY(stim->send({1.0, 0.0, 0.0, 0.0}));
  }

  void slowPeerLateAckIsNotTheNextOne() {
    FakeRehamove3 peer;
    peer.setLateDelay(std::chrono::milliseconds(kTestTimeout_ms + 200));
    peer.setScript([](Command c, int n) {
      if (c == Command::MlUpdate && n == 0) {
        return FakeRehamove3::Answer{Reply::Late, 0};
      }
      return c == Command::MlUpdate && n == 1 ? FakeRehamove3::Answer{Reply::Refuse, 2}
                                              : FakeRehamove3::Answer{};
    });
    auto stim = openOn(peer);
    QVERIFY(stim);
    QVERIFY(!stim->send(kCharges));  // missing
    QTRY_COMPARE(peer.lateWritten(), 1);
    // The late positive acknowledgement (old packet number) is on the line; update 1 is refused.
    QVERIFY(!stim->send(kCharges));
    const AckCounts c = stim->counts();
    QCOMPARE(c.missing, std::uint64_t{1});
    QCOMPARE(c.nacked, std::uint64_t{1});
    QVERIFY(c.stray >= 1);
    QVERIFY(stim->send(kCharges));
  }

  void garbageTruncatedAndBitFlippedInput() {
    FakeRehamove3 peer;
    peer.setScript([](Command c, int n) {
      if (c != Command::MlUpdate) {
        return FakeRehamove3::Answer{};
      }
      const Reply r[] = {Reply::GarbageThenAck, Reply::Truncated, Reply::BitFlipped, Reply::Ack};
      return FakeRehamove3::Answer{r[std::min(n, 3)], 0};
    });
    auto stim = openOn(peer, 200);
    QVERIFY(stim);
    QVERIFY(stim->send({1.0, 0.0, 0.0, 0.0}));   // garbage before the acknowledgement is skipped
    QVERIFY(stim->send({2.0, 0.0, 0.0, 0.0}));   // a cut frame, then the whole one
    QVERIFY(!stim->send({3.0, 0.0, 0.0, 0.0}));  // a flipped bit is no acknowledgement
    QVERIFY(stim->counts().rejected >= 3);
    QTRY_COMPARE(peer.count(Command::MlStop), 1);
    peer.inject({0xF0, 0x81, 0x00, 0x0F, 0x12, 0x34});  // unsolicited junk between commands
    QTRY_VERIFY(stim->counts().rejected >= 5);
    QVERIFY(stim->send({3.0, 0.0, 0.0, 0.0}));
    QTRY_VERIFY(support::settled(stim->counts()));
  }

  void electrodeErrorInTheChannelStates() {
    FakeRehamove3 peer;
    auto stim = openOn(peer, kTestTimeout_ms, 100);
    QVERIFY(stim);
    QVERIFY(stim->send(kCharges));
    peer.setChannelState(2, ChannelState::ElectrodeError);
    QTRY_VERIFY(stim->deviceFault());
    QTRY_VERIFY(peer.count(Command::MlStop) >= 1);
    QVERIFY(!peer.stimulating());
    QVERIFY(!stim->send(kCharges));
    QVERIFY(!stim->send({0.0, 0.0, 0.0, 0.0}));  // from then on
    const std::string text = stim->description();
    QVERIFY2(text.find("electrode problem on channel 2 (anterior deltoid)") != std::string::npos,
             text.c_str());
    QVERIFY2(text.find("check that the electrodes") != std::string::npos, text.c_str());
  }

  void pulseTimeoutInAnAcknowledgement() {
    FakeRehamove3 peer;
    peer.setScript(refuseNth(Command::MlUpdate, 1, Reply::Refuse, 16));
    auto stim = openOn(peer);
    QVERIFY(stim);
    QVERIFY(stim->send(kCharges));
    QVERIFY(!stim->send({1.0, 0.0, 0.0, 0.0}));
    QVERIFY(stim->deviceFault());
    QTRY_VERIFY(peer.count(Command::MlStop) >= 1);
    QVERIFY2(stim->description().find("pulse timeout") != std::string::npos, stim->description().c_str());
    QVERIFY(!stim->send({1.0, 0.0, 0.0, 0.0}));
  }

  void invalidChargesAreRefusedBeforeEncoding() {
    FakeRehamove3 peer;
    Rehamove3Options options;
    options.port = peer.path();
    options.ack_timeout_ms = kTestTimeout_ms;
    options.init_timeout_ms = 2 * kTestTimeout_ms;
    options.max_charge_uC = {20.0, 20.0, 20.0, 20.0};
    auto opened = Rehamove3Stimulator::open(options);
    QVERIFY(opened.ok());
    auto& stim = *opened.value();
    QVERIFY(!stim.send({std::nan(""), 0.0, 0.0, 0.0}));
    QVERIFY(!stim.send({0.0, 25.0, 0.0, 0.0}));
    QVERIFY(!stim.send({0.0, 0.0, -1.0, 0.0}));
    QCOMPARE(stim.counts().refused, std::uint64_t{3});
    QVERIFY2(stim.description().find("deltoid_post") != std::string::npos, stim.description().c_str());
    QCOMPARE(peer.count(Command::MlUpdate), 0);
    QVERIFY(stim.send({20.0, 0.0, 0.0, 0.0}));
  }

  void peerVanishes() {
    FakeRehamove3 peer;
    auto stim = openOn(peer);
    QVERIFY(stim);
    QVERIFY(stim->send(kCharges));
    peer.vanish();
    QVERIFY(!stim->send({1.0, 0.0, 0.0, 0.0}));
    support::checkGone(stim, kCharges);
  }

  void stopAllFromAnotherThread() {
    FakeRehamove3 peer;
    auto stim = openOn(peer);
    QVERIFY(stim);
    const int acked = support::sendWhileStopping(*stim, std::chrono::milliseconds(3), 50, [&](int i) {
      return stim->send({0.5 + 0.1 * (i % 7), 0.0, 0.0, 0.0});
    });
    QTRY_VERIFY(support::settled(stim->counts()));
    QVERIFY(peer.count(Command::MlStop) >= 1);
    QCOMPARE(peer.updatesWhileStopped(), 0);  // every update after a stop came after a new Ml_init
    QVERIFY(acked > 0);
  }
};

QTEST_GUILESS_MAIN(TstRehamove3Stimulator)
#include "tst_rehamove3_stimulator.moc"
