// The board's rules (docs/EXOBOARD_PROTOCOL.md 3 and 5) on BoardLogic with a virtual clock, so the
// exact times hold with no thread and no load: a Sample every 10 ms with the board's time, missed periods
// skipped, brake commands applied and acknowledged, the 100 ms watchdog, and the Exoskeleton adapter.

#include "devices/exo_board/exoboard_board.h"

#include <QtTest>

#include <cmath>
#include <vector>

using namespace reachstim;
using namespace reachstim::exoboard;

namespace {

class Hardware : public BoardHardware {
 public:
  EncoderReading readEncoders() override {
    ++reads;
    return encoders;
  }
  void driveBrakes(const BrakeArray& lock) override { drives.push_back(lock); }

  EncoderReading encoders;
  int reads = 0;
  std::vector<BrakeArray> drives;
};

// The board with its output decoded.
struct Bench {
  Hardware hardware;
  std::vector<Frame> sent;
  StreamDecoder decoder;
  BoardLogic board{hardware, BoardOptions{}, [this](std::span<const std::uint8_t> bytes) {
                     decoder.feedAll(bytes, [this](const Frame& frame) { sent.push_back(frame); });
                   }};
  std::uint16_t hostSequence = 0;

  // A frame from the host at `now_us`, after everything the board had to do before then.
  void fromHost(const Frame& frame, std::uint64_t now_us) {
    runUntil(now_us);
    board.receive(encodeFrame(frame).view(), now_us);
  }
  // Runs the board up to `to_us` the way its runner does: woken at each deadline.
  void runUntil(std::uint64_t to_us) {
    while (board.nextDeadline_us() <= to_us) {
      board.poll(board.nextDeadline_us());
    }
  }
  std::vector<Sample> samples() const {
    std::vector<Sample> out;
    for (const Frame& frame : sent) {
      if (auto sample = parseSample(frame)) {
        out.push_back(*sample);
      }
    }
    return out;
  }
};

constexpr BrakeArray kAllLocked{true, true, true};

}  // namespace

class TestExoBoardBoard : public QObject {
  Q_OBJECT

 private slots:
  void powerUpLocksAndSaysHello() {
    Bench bench;
    bench.board.start(0);
    QCOMPARE(bench.hardware.drives.size(), std::size_t{1});
    QVERIFY(bench.hardware.drives[0] == kAllLocked);
    QVERIFY(!bench.sent.empty());
    const auto hello = parseHello(bench.sent[0]);
    QVERIFY(hello);
    QCOMPARE(hello->role, kRoleBoard);
    QCOMPARE(hello->sample_rate_hz, std::uint16_t{100});
    QVERIFY(bench.board.hostTimedOut());  // no host yet: the watchdog holds the brakes
  }

  void samplesEveryTenMillisecondsWithTheBoardsTime() {
    Bench bench;
    bench.hardware.encoders.angles_rad = {0.5, -0.25, 1.0};
    bench.board.start(0);
    bench.runUntil(1'000'000);
    const std::vector<Sample> samples = bench.samples();
    QCOMPARE(samples.size(), std::size_t{101});  // t = 0, 10, ..., 1000 ms
    for (std::size_t i = 0; i < samples.size(); ++i) {
      QCOMPARE(samples[i].time_us, std::uint64_t{10'000 * i});
    }
    QCOMPARE(samples[0].angle_urad[1], -250'000);
    QCOMPARE(samples[0].brakes_locked, std::uint8_t{0x07});
    QCOMPARE(samples[0].flags, kFlagHostTimeout);
    // Frame sequence numbers count up across all types.
    for (std::size_t i = 1; i < bench.sent.size(); ++i) {
      QCOMPARE(bench.sent[i].sequence, static_cast<std::uint16_t>(bench.sent[i - 1].sequence + 1));
    }
  }

  void missedPeriodsAreSkippedNotBurst() {
    Bench bench;
    bench.board.start(0);
    bench.board.poll(0);
    bench.board.poll(55'000);  // the board's thread woke 45 ms late
    bench.board.poll(56'000);
    bench.runUntil(70'000);
    std::vector<std::uint64_t> times;
    for (const Sample& s : bench.samples()) {
      times.push_back(s.time_us);
    }
    QCOMPARE(times, (std::vector<std::uint64_t>{0, 55'000, 60'000, 70'000}));
  }

  void brakeCommandIsAppliedAndAcknowledged() {
    Bench bench;
    bench.board.start(0);
    bench.fromHost(makeHeartbeat(bench.hostSequence++), 1'000);
    bench.fromHost(makeFrame(BrakeCommand{0x05}, 42), 2'000);
    QVERIFY(bench.hardware.drives.back() == (BrakeArray{true, false, true}));
    const auto ack = parseBrakeAck(bench.sent.back());
    QVERIFY(ack);
    QCOMPARE(ack->command_sequence, std::uint16_t{42});
    QCOMPARE(ack->applied, std::uint8_t{0x05});
    QVERIFY(!bench.board.hostTimedOut());
    bench.runUntil(20'000);
    QCOMPARE(bench.samples().back().brakes_locked, std::uint8_t{0x05});
    QCOMPARE(bench.samples().back().flags, std::uint8_t{0});
    // Bits above the three joints are ignored.
    bench.fromHost(makeFrame(BrakeCommand{0xF8}, 43), 21'000);
    QCOMPARE(parseBrakeAck(bench.sent.back())->applied, std::uint8_t{0x00});
  }

  void watchdogLocksAtExactlyOneHundredMilliseconds() {
    Bench bench;
    bench.board.start(0);
    bench.fromHost(makeFrame(BrakeCommand{0x00}, 0), 5'000);
    // Heartbeats every 20 ms keep it open.
    std::uint64_t t = 5'000;
    for (; t <= 505'000; t += 20'000) {
      bench.runUntil(t);
      bench.fromHost(makeHeartbeat(bench.hostSequence++), t);
    }
    const std::uint64_t lastBeat = t - 20'000;
    QVERIFY(bench.hardware.drives.back() == (BrakeArray{false, false, false}));
    QCOMPARE(bench.board.counters().host_timeouts, std::uint64_t{0});
    // Silence: still open 1 us before the 100 ms, locked at the 100 ms (the runner wakes for it).
    bench.runUntil(lastBeat + 99'999);
    QVERIFY(bench.hardware.drives.back() == (BrakeArray{false, false, false}));
    QCOMPARE(bench.board.nextDeadline_us(), lastBeat + 100'000);
    bench.runUntil(lastBeat + 100'000);
    QVERIFY(bench.hardware.drives.back() == kAllLocked);
    QCOMPARE(bench.board.counters().host_timeouts, std::uint64_t{1});
    bench.runUntil(lastBeat + 110'000);
    QVERIFY(bench.samples().back().flags & kFlagHostTimeout);
    QCOMPARE(bench.samples().back().brakes_locked, std::uint8_t{0x07});
    // A heartbeat does not release the brakes; a command does.
    bench.fromHost(makeHeartbeat(bench.hostSequence++), lastBeat + 120'000);
    QVERIFY(bench.hardware.drives.back() == kAllLocked);
    bench.fromHost(makeFrame(BrakeCommand{0x02}, 9), lastBeat + 121'000);
    QVERIFY(bench.hardware.drives.back() == (BrakeArray{false, true, false}));
    QVERIFY(!bench.board.hostTimedOut());
  }

  void badFramesDoNotFeedTheWatchdog() {
    Bench bench;
    bench.board.start(0);
    bench.fromHost(makeFrame(BrakeCommand{0x00}, 0), 0);
    EncodedFrame broken = encodeFrame(makeHeartbeat(1));
    broken.bytes[3] ^= 0x01;
    bench.runUntil(90'000);
    bench.board.receive(broken.view(), 90'000);
    bench.runUntil(100'000);
    QVERIFY(bench.hardware.drives.back() == kAllLocked);
    QCOMPARE(bench.board.counters().decoder.crc_errors, std::uint64_t{1});
    // A good frame of a type the board does not take still shows the host is alive, and is counted.
    Frame sample = makeFrame(Sample{}, 2);
    bench.fromHost(sample, 101'000);
    QCOMPARE(bench.board.counters().unknown_frames, std::uint64_t{1});
  }

  void helloIsAnswered() {
    Bench bench;
    bench.board.start(0);
    bench.runUntil(1'000);
    const std::size_t before = bench.sent.size();
    bench.fromHost(makeFrame(Hello{}, 0), 1'000);
    QCOMPARE(bench.sent.size(), before + 1);
    QCOMPARE(parseHello(bench.sent.back())->role, kRoleBoard);
  }

  void streamingCanBeStopped() {
    Bench bench;
    bench.board.start(0);
    bench.runUntil(20'000);
    bench.board.setStreaming(false);
    const std::size_t before = bench.samples().size();
    bench.runUntil(200'000);
    QCOMPARE(bench.samples().size(), before);
    bench.board.setStreaming(true);
    bench.runUntil(210'000);
    QCOMPARE(bench.samples().size(), before + 1);  // resumes on its 10 ms grid
    QCOMPARE(bench.samples().back().time_us, std::uint64_t{210'000});
  }

  void encoderFaultsAndNaNAreFlagged() {
    Bench bench;
    bench.hardware.encoders.angles_rad = {0.1, std::nan(""), 0.3};
    bench.hardware.encoders.fault = {true, false, false};
    bench.board.start(0);
    bench.board.poll(0);
    QCOMPARE(bench.samples().back().flags & kFlagEncoderFaultMask, 0x03);
  }

  void exoskeletonAdapter() {
    struct Exo : Exoskeleton {
      ExoskeletonReading read() override { return reading; }
      void setBrakes(const BrakeArray& lock) override { brakes = lock; }
      void lockAllBrakes() override { brakes = {true, true, true}; }
      ExoskeletonReading reading;
      BrakeArray brakes{};
    } exo;
    exo.reading.angles = {0.1, 0.2, 0.3};
    exo.reading.valid = true;
    ExoskeletonBoardHardware hardware(exo);
    QVERIFY(hardware.readEncoders().angles_rad == exo.reading.angles);
    QVERIFY(hardware.readEncoders().fault == (std::array<bool, 3>{false, false, false}));
    exo.reading.valid = false;
    QVERIFY(hardware.readEncoders().fault == (std::array<bool, 3>{true, true, true}));
    hardware.driveBrakes({false, true, false});
    QVERIFY(exo.brakes == (BrakeArray{false, true, false}));
  }
};

QTEST_GUILESS_MAIN(TestExoBoardBoard)
#include "tst_exoboard_board.moc"
