// The host (ExoBoardHost on QSerialPort) against the board side (BoardFdRunner) over a pseudo-terminal
// pair: the board runs on the master, QSerialPort opens the slave's path. Checks the angles with the
// board's time, the brake command and its acknowledgement, both halves of the heartbeat rule, encoder
// faults, the board vanishing, and the supervisor's view of a board that stops.
//
// Margins: these tests must hold on a loaded 2-core machine where a thread can wait tens of ms for a
// CPU. Each timing bound therefore has a hard side that follows from the rule alone (the board never locks
// before 100 ms of silence; the host never calls a sample stale before 50 ms) and a generous side (the
// rule's time + 150 ms) that still fails if the mechanism is missing (then nothing happens at all).

#include "devices/exo_board/exoboard_board.h"
#include "devices/exo_board/exoboard_host.h"
#include "devices/serial/pseudo_terminal.h"
#include "engine/safety/supervisor.h"

#include <QtTest>

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

using namespace reachstim;
using namespace reachstim::exoboard;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kMarginMs = 150;  // scheduling slack on a loaded 2-core machine, see the header

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The encoders and brake drivers behind the board, set and watched by the test thread.
class FakeHardware : public BoardHardware {
 public:
  EncoderReading readEncoders() override {
    std::lock_guard lock(mutex_);
    return encoders_;
  }
  void driveBrakes(const BrakeArray& lock) override {
    std::lock_guard guard(mutex_);
    brakes_ = lock;
    lastDrive_ = Clock::now();
  }
  void set(const JointArray& angles, std::array<bool, kJointCount> fault = {}) {
    std::lock_guard lock(mutex_);
    encoders_.angles_rad = angles;
    encoders_.fault = fault;
  }
  BrakeArray brakes() const {
    std::lock_guard lock(mutex_);
    return brakes_;
  }
  Clock::time_point lastDrive() const {
    std::lock_guard lock(mutex_);
    return lastDrive_;
  }

 private:
  mutable std::mutex mutex_;
  EncoderReading encoders_;
  BrakeArray brakes_{};
  Clock::time_point lastDrive_{};
};

constexpr BrakeArray kAllLocked{true, true, true};

HostOptions hostOn(const serial::PseudoTerminal& pty) {
  HostOptions options;
  options.port = pty.path();
  return options;
}

// A minimal host written with the protocol only, so the test alone decides when heartbeats stop.
class RawHost {
 public:
  explicit RawHost(int fd) : fd_(fd) {}
  void send(const Frame& frame) {
    const EncodedFrame encoded = encodeFrame(frame);
    QCOMPARE(::write(fd_, encoded.bytes.data(), encoded.size), static_cast<ssize_t>(encoded.size));
  }
  void heartbeat() { send(makeHeartbeat(sequence_++)); }
  std::uint16_t brakes(std::uint8_t lock) {
    const std::uint16_t sequence = sequence_++;
    send(makeFrame(BrakeCommand{lock}, sequence));
    return sequence;
  }
  // Reads what is there (non-blocking) and returns the newest sample and ack seen so far.
  void drain() {
    std::uint8_t buffer[512];
    for (;;) {
      pollfd pfd{fd_, POLLIN, 0};
      if (::poll(&pfd, 1, 0) <= 0) {
        return;
      }
      const ssize_t got = ::read(fd_, buffer, sizeof buffer);
      if (got <= 0) {
        return;
      }
      decoder_.feedAll({buffer, static_cast<std::size_t>(got)}, [&](const Frame& frame) {
        if (auto sample = parseSample(frame)) {
          sample_ = *sample;
        } else if (auto ack = parseBrakeAck(frame)) {
          ack_ = *ack;
        }
      });
    }
  }
  Sample sample_{};
  std::optional<BrakeAck> ack_;

 private:
  int fd_;
  std::uint16_t sequence_ = 0;
  StreamDecoder decoder_;
};

}  // namespace

class TestExoBoardLink : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    auto pty = serial::PseudoTerminal::open();
    if (!pty) {
      QFAIL("no pseudo-terminal available (openpty failed): these tests are the proof of the backend");
    }
    // The slave stays open with it, so the master never sees a hang-up while the host reopens the slave.
    pty_ = std::move(pty.value());
    hardware_ = std::make_unique<FakeHardware>();
    board_ = std::make_unique<BoardFdRunner>(pty_.master(), *hardware_);
  }
  void cleanup() {
    board_.reset();
    hardware_.reset();
    pty_.close();
  }

  void openFailsClearly() {
    auto missing = ExoBoardHost::open(HostOptions{"/dev/no-such-exoboard"});
    QVERIFY(!missing);
    QVERIFY2(missing.error().find("/dev/no-such-exoboard") != std::string::npos, missing.error().c_str());
    QVERIFY(!ExoBoardHost::open(HostOptions{}));

    // A port with nobody behind it (the board is not started).
    HostOptions options = hostOn(pty_);
    options.connect_timeout_ms = 200;
    const auto t0 = Clock::now();
    auto silent = ExoBoardHost::open(options);
    QVERIFY(!silent);
    QVERIFY2(silent.error().find("no Hello") != std::string::npos, silent.error().c_str());
    QVERIFY(msSince(t0) < 200 + 1000);  // bounded by the timeout (plus thread start and teardown)
  }

  void anglesArriveWithTheBoardsTime() {
    hardware_->set({0.25, -0.5, 1.125});
    const auto boardStart = Clock::now();  // before start(): the board's clock starts inside it
    board_->start();
    auto opened = ExoBoardHost::open(hostOn(pty_));
    QVERIFY2(opened, opened ? "" : opened.error().c_str());
    ExoBoardHost& host = *opened.value();
    QVERIFY2(host.description().find("protocol 1.0") != std::string::npos, host.description().c_str());
    QVERIFY(QTest::qWaitFor([&] { return host.read().valid; }, 1000));
    ExoskeletonReading first = host.read();
    QCOMPARE_LE(std::abs(first.angles[0] - 0.25), 1e-6);  // microradian resolution on the wire
    QCOMPARE_LE(std::abs(first.angles[1] + 0.5), 1e-6);
    QCOMPARE_LE(std::abs(first.angles[2] - 1.125), 1e-6);
    QVERIFY(first.brakes_locked == kAllLocked);  // open() left the board locked
    // The board's clock (0 at its start), not the host's: never ahead of the time since the board started.
    QVERIFY(first.sample_time_s >= 0.0 && first.sample_time_s * 1000 <= msSince(boardStart));

    // One second of tick-like reads: the sample time advances with the board's clock, and the rate.
    const HostCounters before = host.counters();
    const auto t0 = Clock::now();
    int reads = 0;
    int validReads = 0;
    while (msSince(t0) < 1000) {
      validReads += host.read().valid ? 1 : 0;
      ++reads;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    const double elapsed_s = msSince(t0) / 1000;
    const ExoskeletonReading last = host.read();
    const HostCounters after = host.counters();
    const double rate_Hz = static_cast<double>(after.samples - before.samples) / elapsed_s;
    const double boardAdvance_s = last.sample_time_s - first.sample_time_s;
    qInfo("pty: %.1f samples/s, board time advanced %.3f s in %.3f s, %d of %d reads valid, %llu frames lost",
          rate_Hz, boardAdvance_s, elapsed_s, validReads, reads,
          static_cast<unsigned long long>(after.lost_frames));
    // 100 Hz nominal (measured 100.5 Hz idle). The emulated board skips a period when its thread wakes
    // more than 10 ms late, as under a load of 8 on 2 cores (measured 71-79 Hz there); 50 Hz still
    // proves a stream twice the tick's rate, and the upper bound proves there are no catch-up bursts.
    QCOMPARE_GE(rate_Hz, 50.0);
    QCOMPARE_LE(rate_Hz, 105.0);
    QVERIFY(std::abs(boardAdvance_s - elapsed_s) < 0.2);
    // Idle: every read valid. A load of 12 on 2 cores stalled the board or the I/O thread past 50 ms
    // for up to 6 % of the reads (measured); a wrong staleness rule (units, clock) makes nearly all
    // invalid, so 80 % still tells them apart.
    QVERIFY(validReads >= reads * 80 / 100);
    QCOMPARE(after.decoder.crc_errors, std::uint64_t{0});
  }

  void brakeCommandIsAcknowledgedAndReported() {
    board_->start();
    auto opened = ExoBoardHost::open(hostOn(pty_));
    QVERIFY2(opened, opened ? "" : opened.error().c_str());
    ExoBoardHost& host = *opened.value();
    QVERIFY(QTest::qWaitFor([&] { return host.read().valid; }, 1000));  // the ack then updates a reading
    const std::uint64_t acksBefore = host.counters().brake_acks;

    const BrakeArray elbowFree{true, true, false};
    const auto t0 = Clock::now();
    host.setBrakes(elbowFree);
    while (!(host.read().brakes_locked == elbowFree) && msSince(t0) < 1000) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    const double reported_ms = msSince(t0);
    QVERIFY(host.read().brakes_locked == elbowFree);
    qInfo("setBrakes() to the board driving the brakes: %.2f ms; to the reported state in read(): %.2f ms",
          std::chrono::duration<double, std::milli>(hardware_->lastDrive() - t0).count(), reported_ms);
    QVERIFY(hardware_->brakes() == elbowFree);
    const HostCounters c = host.counters();
    QCOMPARE_GT(c.brake_acks, acksBefore);
    QCOMPARE(board_->brakesDriven(), std::uint8_t{0x03});

    // The host's heartbeat (every 20 ms, from its I/O thread) keeps the brakes where they were put.
    QTest::qWait(500);
    QCOMPARE(board_->counters().host_timeouts, std::uint64_t{0});
    QVERIFY(host.read().brakes_locked == elbowFree);
    const std::uint64_t beats = board_->counters().heartbeats_received;
    QCOMPARE_GE(beats, std::uint64_t{20});  // 500 ms + the set-up at 20 ms

    host.setBrakes(kAllLocked);
    QVERIFY(QTest::qWaitFor([&] { return host.read().brakes_locked == kAllLocked; }, 1000));
    QVERIFY(hardware_->brakes() == kAllLocked);
  }

  // The emergency stop's immediate path: another thread locks every brake while the tick has one
  // released; the board drives the lock without any further tick, and the tick's next request (the same
  // release as before) still goes out afterwards.
  void lockAllBrakesFromAnotherThread() {
    board_->start();
    auto opened = ExoBoardHost::open(hostOn(pty_));
    QVERIFY2(opened, opened ? "" : opened.error().c_str());
    ExoBoardHost& host = *opened.value();
    const BrakeArray elbowFree{true, true, false};
    host.setBrakes(elbowFree);
    QVERIFY(QTest::qWaitFor([&] { return hardware_->brakes() == elbowFree; }, 1000));

    std::thread other([&] { host.lockAllBrakes(); });
    other.join();
    QVERIFY(QTest::qWaitFor([&] { return hardware_->brakes() == kAllLocked; }, 1000));
    QVERIFY(QTest::qWaitFor([&] { return host.read().brakes_locked == kAllLocked; }, 1000));

    host.setBrakes(elbowFree);
    QVERIFY(QTest::qWaitFor([&] { return hardware_->brakes() == elbowFree; }, 1000));
  }

  void boardLocksWhenTheHostsHeartbeatStops() {
    board_->start();
    RawHost raw(pty_.slave());
    raw.heartbeat();
    const std::uint16_t command = raw.brakes(0x00);
    QVERIFY(QTest::qWaitFor(
        [&] {
          raw.drain();
          return raw.ack_ && raw.ack_->command_sequence == command;
        },
        1000));
    QCOMPARE(raw.ack_->applied, std::uint8_t{0x00});
    QVERIFY(hardware_->brakes() == (BrakeArray{false, false, false}));

    // Heartbeats every 20 ms for 300 ms: no lock. (If this thread itself stalled for 100 ms under load,
    // the board was right to lock; that run cannot check this half and says so.)
    double maxGap_ms = 0;
    auto beat = Clock::now();
    for (int i = 0; i < 15; ++i) {
      raw.heartbeat();
      maxGap_ms = std::max(maxGap_ms, msSince(beat));
      beat = Clock::now();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (maxGap_ms < 90) {
      QVERIFY(hardware_->brakes() == (BrakeArray{false, false, false}));
      QCOMPARE(board_->counters().host_timeouts, std::uint64_t{0});
    } else {
      qWarning("heartbeat gap %.0f ms on this loaded machine: the no-lock half is not checked", maxGap_ms);
      raw.brakes(0x00);
      QVERIFY(QTest::qWaitFor(
          [&] {
            return hardware_->brakes() == (BrakeArray{false, false, false});
          },
          1000));
    }
    const std::uint64_t timeoutsBefore = board_->counters().host_timeouts;

    const auto lastBeat = Clock::now();  // taken before the write: the board cannot receive it earlier
    raw.heartbeat();
    QVERIFY(QTest::qWaitFor([&] { return hardware_->brakes() == kAllLocked; }, 100 + kMarginMs + 500));
    const double lockedAfter_ms =
        std::chrono::duration<double, std::milli>(hardware_->lastDrive() - lastBeat).count();
    qInfo("board locked %.1f ms after the last host heartbeat", lockedAfter_ms);
    QCOMPARE_GE(lockedAfter_ms, 99.0);  // never before the 100 ms (1 ms: clock granularity)
    QCOMPARE_LE(lockedAfter_ms, 100.0 + kMarginMs);
    QVERIFY(board_->hostTimedOut());
    QCOMPARE(board_->counters().host_timeouts, timeoutsBefore + 1);
    // The samples say so.
    QVERIFY(QTest::qWaitFor(
        [&] {
          raw.drain();
          return raw.sample_.brakes_locked == 0x07 && (raw.sample_.flags & kFlagHostTimeout);
        },
        1000));

    // Heartbeats alone do not release them; the next command does.
    raw.heartbeat();
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    QVERIFY(hardware_->brakes() == kAllLocked);
    raw.brakes(0x04);
    QVERIFY(QTest::qWaitFor([&] { return hardware_->brakes() == (BrakeArray{false, false, true}); }, 1000));
    QVERIFY(!board_->hostTimedOut());
  }

  void hostReadsInvalidWhenTheBoardStopsStreaming() {
    board_->start();
    auto opened = ExoBoardHost::open(hostOn(pty_));
    QVERIFY2(opened, opened ? "" : opened.error().c_str());
    ExoBoardHost& host = *opened.value();
    QVERIFY(QTest::qWaitFor([&] { return host.read().valid; }, 1000));

    // The supervisor, ticking at 25 Hz on real time, sees what the tick would see.
    EmergencyStop estop;
    SafetyLimits limits;
    limits.max_charge_uC = {10, 10, 10, 10};
    limits.angle_min = {-4, -4, -4};
    limits.angle_max = {4, 4, 4};
    SafetySupervisor supervisor(limits, estop);
    const auto tickStart = Clock::now();
    std::uint64_t tickIndex = 0;
    auto tick = [&] {
      const ExoskeletonReading reading = host.read();
      SensorFrame frame;
      frame.time_s = reading.sample_time_s;
      frame.angles = reading.angles;
      frame.angles_valid = reading.valid;
      frame.brakes_locked = reading.brakes_locked;
      frame.stimulator_ack = true;
      TickContext context;
      context.index = tickIndex++;
      context.now_s = msSince(tickStart) / 1000;
      context.scheduled_s = context.now_s;
      Event event;
      supervisor.supervise(frame, ActuatorCommand{{0, 0, 0, 0}, {false, true, true}}, context, &event);
      return event;
    };
    for (int i = 0; i < 5; ++i) {
      tick();
      std::this_thread::sleep_for(std::chrono::milliseconds(40));
    }
    QVERIFY2(!supervisor.latched(), supervisor.lastFaultReason());

    const auto stopped = Clock::now();
    board_->setStreaming(false);
    while (host.read().valid && msSince(stopped) < 1000) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    const double invalidAfter_ms = msSince(stopped);
    qInfo("host reading invalid %.1f ms after the board stopped streaming", invalidAfter_ms);
    QVERIFY(!host.read().valid);
    QCOMPARE_LE(invalidAfter_ms, 50.0 + kMarginMs);
    QVERIFY(host.connected());  // stale, not gone

    Event fault;
    while (!supervisor.latched() && msSince(stopped) < 2000) {
      const Event event = tick();
      if (hasEvent(event)) {
        fault = event;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(40));
    }
    const double latchedAfter_ms = msSince(stopped);
    qInfo("supervisor latched %.1f ms after the board stopped: %s", latchedAfter_ms, fault.detail.data());
    QVERIFY(supervisor.latched());
    QVERIFY2(QByteArray(fault.detail.data()).contains("stale"), fault.detail.data());
    QCOMPARE_LE(latchedAfter_ms, limits.sensor_stale_after_s * 1000 + 40 + kMarginMs);

    // Streaming again: fresh readings.
    board_->setStreaming(true);
    QVERIFY(QTest::qWaitFor([&] { return host.read().valid; }, 1000));
  }

  void boardRestartKeepsTheTimeAdvancing() {
    board_->start();
    auto opened = ExoBoardHost::open(hostOn(pty_));
    QVERIFY2(opened, opened ? "" : opened.error().c_str());
    ExoBoardHost& host = *opened.value();
    const BrakeArray elbowFree{true, true, false};
    host.setBrakes(elbowFree);
    QTest::qWait(300);
    QVERIFY(host.read().valid);
    QVERIFY(host.read().brakes_locked == elbowFree);
    const double before_s = host.read().sample_time_s;
    QCOMPARE_GE(before_s, 0.25);

    // Power-cycle: a new board on the same line, its clock from 0 and its brakes locked.
    board_.reset();
    board_ = std::make_unique<BoardFdRunner>(pty_.master(), *hardware_);
    board_->start();
    QVERIFY(QTest::qWaitFor([&] { return host.counters().board_restarts == 1; }, 1000));
    QVERIFY(QTest::qWaitFor([&] { return host.read().valid; }, 1000));
    const double after_s = host.read().sample_time_s;
    QCOMPARE_GT(after_s, before_s);
    QVERIFY(after_s < before_s + 0.5);  // continued, not jumped
    // The new board powered up locked and was told the tick's current request at its Hello.
    QVERIFY(QTest::qWaitFor([&] { return host.read().brakes_locked == elbowFree; }, 1000));
    QVERIFY(hardware_->brakes() == elbowFree);
  }

  void encoderFaultMakesReadingsInvalid() {
    hardware_->set({0.1, 0.2, 0.3});
    board_->start();
    auto opened = ExoBoardHost::open(hostOn(pty_));
    QVERIFY2(opened, opened ? "" : opened.error().c_str());
    ExoBoardHost& host = *opened.value();
    QVERIFY(QTest::qWaitFor([&] { return host.read().valid; }, 1000));
    hardware_->set({0.1, 0.2, 0.3}, {false, true, false});
    QVERIFY(QTest::qWaitFor([&] { return !host.read().valid; }, 1000));
    QVERIFY(
        QTest::qWaitFor([&] { return host.description().find("encoder fault") != std::string::npos; }, 1000));
    QCOMPARE(host.counters().board_flags & kFlagEncoderFaultMask, 0x02);
    hardware_->set({0.1, 0.2, std::nan("")});  // a NaN from the encoder is a fault too
    QVERIFY(
        QTest::qWaitFor([&] { return (host.counters().board_flags & kFlagEncoderFaultMask) == 0x04; }, 1000));
    QVERIFY(!host.read().valid);
    hardware_->set({0.1, 0.2, 0.3});
    QVERIFY(QTest::qWaitFor([&] { return host.read().valid; }, 1000));
  }

  void boardVanishing() {
    board_->start();
    auto opened = ExoBoardHost::open(hostOn(pty_));
    QVERIFY2(opened, opened ? "" : opened.error().c_str());
    std::unique_ptr<ExoBoardHost> host = std::move(opened.value());
    QVERIFY(QTest::qWaitFor([&] { return host->read().valid; }, 1000));

    board_->stop();
    pty_.closeMaster();  // the cable is pulled
    const auto gone = Clock::now();
    while (host->read().valid && msSince(gone) < 1000) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    QCOMPARE_LE(msSince(gone), 50.0 + kMarginMs);
    QVERIFY(QTest::qWaitFor([&] { return !host->connected(); }, 1000));
    qInfo("after the board vanished: %s", host->description().c_str());
    QVERIFY2(host->description().find("disconnected") != std::string::npos, host->description().c_str());
    for (int i = 0; i < 10; ++i) {  // the tick keeps going: harmless, and still invalid
      host->setBrakes({i % 2 == 0, false, false});
      QVERIFY(!host->read().valid);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    host.reset();  // closing a vanished port is fine too
  }

 private:
  serial::PseudoTerminal pty_;
  std::unique_ptr<FakeHardware> hardware_;
  std::unique_ptr<BoardFdRunner> board_;
};

QTEST_GUILESS_MAIN(TestExoBoardLink)
#include "tst_exoboard_link.moc"
