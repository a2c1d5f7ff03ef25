#include "devices/sciencemode1/rehastim1_stimulator.h"

#include "devices/serial/port_failure.h"
#include "devices/serial/serial_latency.h"
#include "devices/serial/serial_settings.h"

#include <QLoggingCategory>
#include <QSerialPort>
#include <QThread>

#include <chrono>
#include <future>

namespace reachstim::sciencemode1 {

namespace {

Q_LOGGING_CATEGORY(lcSm1, "reachstim.sciencemode1")

using Clock = std::chrono::steady_clock;
// How long send() waits beyond the I/O thread's own deadline for it to hand the answer back.
constexpr auto kHandbackMargin = std::chrono::milliseconds(2);
// How often an idle I/O thread looks at the port (stray bytes, a vanished device).
constexpr auto kIdlePoll = std::chrono::milliseconds(50);

int remaining_ms(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::microseconds>(deadline - Clock::now()).count();
  return left <= 0 ? 0 : static_cast<int>((left + 999) / 1000);
}

}  // namespace

// Everything only the I/O thread touches.
struct Rehastim1Stimulator::Io {
  QSerialPort* port = nullptr;
  bool initialised = false;
  std::string vanished;  // why the port was given up; empty while it works
};

Rehastim1Stimulator::Rehastim1Stimulator(const Rehastim1Options& options) : options_(options) {}

namespace {

// ScienceMode 1's line (docs/SCIENCEMODE.md 5.1).
const serial::SerialSettings kSm1Line{115200, QSerialPort::Data8, QSerialPort::NoParity, QSerialPort::TwoStop,
                                      QSerialPort::HardwareControl};

}  // namespace

Result<std::unique_ptr<Rehastim1Stimulator>> Rehastim1Stimulator::open(const Rehastim1Options& options) {
  if (options.port.empty()) {
    return Error{"RehaStim 1: no serial port given"};
  }
  if (options.ack_timeout_ms <= 0 || options.init_timeout_ms <= 0) {
    return Error{"RehaStim 1: the acknowledgement timeouts must be positive"};
  }
  std::unique_ptr<Rehastim1Stimulator> self(new Rehastim1Stimulator(options));
  std::promise<std::string> opened;
  std::future<std::string> result = opened.get_future();
  Rehastim1Stimulator* raw = self.get();
  self->thread_.reset(QThread::create([raw, &opened] {
    QSerialPort port;
    Io io;
    io.port = &port;
    if (std::string bad = serial::openConfigured(port, raw->options_.port, kSm1Line, lcSm1()); !bad.empty()) {
      opened.set_value(bad);
      return;
    }
    qCInfo(lcSm1) << raw->options_.port.c_str() << ":"
                  << serial::requestLowLatency(raw->options_.port, static_cast<int>(port.handle())).c_str();
    raw->ioLoop(io, opened);
  }));
  self->thread_->start();
  const std::string error = result.get();
  if (!error.empty()) {
    self->thread_->wait();
    return Error{"RehaStim 1: " + error};
  }
  return self;
}

Rehastim1Stimulator::~Rehastim1Stimulator() {
  if (thread_) {
    {
      std::lock_guard lock(mutex_);
      quit_ = true;
    }
    wake_.notify_all();
    thread_->wait();
  }
}

void Rehastim1Stimulator::ioLoop(Io& io, std::promise<std::string>& opened) {
  QSerialPort& port = *io.port;

  // False (and io.vanished says why) when the port is gone; a timeout is not an error.
  const auto portOk = [&]() {
    if (std::string failure = serial::portFailure(port); !failure.empty()) {
      if (io.vanished.empty()) {
        io.vanished = failure;
      }
      return false;
    }
    return true;
  };
  // Reads whatever waits on the line; none of it answers anything we are about to send.
  const auto drain = [&]() {
    port.waitForReadyRead(0);
    char c = 0;
    while (port.getChar(&c)) {
      counters_.stray.fetch_add(1);
    }
    return portOk();
  };
  // One command and its acknowledgement, all before `deadline`.
  const auto exchange = [&](const Packet& packet, Command command, Clock::time_point deadline) {
    if (!drain()) {
      return Ack::Unknown;
    }
    port.write(reinterpret_cast<const char*>(packet.bytes.data()), static_cast<qint64>(packet.size));
    while (port.bytesToWrite() > 0 && remaining_ms(deadline) > 0) {
      if (!port.waitForBytesWritten(remaining_ms(deadline)) && !portOk()) {
        return Ack::Unknown;
      }
    }
    counters_.sent.fetch_add(1);
    if (command == Command::Stop) {
      counters_.stops.fetch_add(1);
    }
    for (;;) {
      char c = 0;
      while (port.getChar(&c)) {
        const Ack ack = decodeAck(static_cast<std::uint8_t>(c), command);
        if (ack != Ack::Unknown && Clock::now() <= deadline) {
          return ack;
        }
        counters_.stray.fetch_add(1);
      }
      const int left = remaining_ms(deadline);
      if (left <= 0 || (!port.waitForReadyRead(left) && !portOk())) {
        return Ack::Unknown;
      }
    }
  };
  // Counts what came back for one command (Unknown: no acknowledgement in time).
  const auto tally = [&](Ack ack) {
    (ack == Ack::Positive   ? counters_.acked
     : ack == Ack::Negative ? counters_.nacked
                            : counters_.missing)
        .fetch_add(1);
    return ack;
  };
  const auto timeout = std::chrono::milliseconds(options_.ack_timeout_ms);
  const auto giveUp = [&]() {
    qCWarning(lcSm1) << options_.port.c_str() << ":" << io.vanished.c_str();
    port.close();
    std::lock_guard lock(mutex_);
    connected_.store(false, std::memory_order_release);
    problem_ = io.vanished;
    answered_ = posted_;
    answer_ = Ack::Unknown;
    done_.notify_all();
  };
  const auto stop = [&]() {
    if (io.vanished.empty()) {
      tally(exchange(encodeStop(), Command::Stop, Clock::now() + timeout));
      io.initialised = false;
    }
  };

  // The first initialisation decides whether open() succeeds.
  connected_.store(true, std::memory_order_release);
  port.clear();
  const Ack first = tally(exchange(encodeInit(reachstimChannelList()).value(), Command::Init,
                                   Clock::now() + std::chrono::milliseconds(options_.init_timeout_ms)));
  if (first != Ack::Positive) {
    connected_.store(false, std::memory_order_release);
    opened.set_value(options_.port + ": the RehaStim " +
                     (first == Ack::Negative ? "refused" : "did not acknowledge") +
                     " the channel list initialisation (is ScienceMode started on the device?)" +
                     (io.vanished.empty() ? "" : "; " + io.vanished));
    return;
  }
  io.initialised = true;
  opened.set_value("");

  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait_for(lock, kIdlePoll, [&] { return quit_ || stopRequested_ || posted_ > taken_; });
    if (quit_ || stopRequested_) {
      stopRequested_ = false;
      const bool last = quit_;
      lock.unlock();
      stop();
      if (last) {
        port.close();
        return;
      }
    } else if (posted_ > taken_) {
      const std::uint64_t seq = posted_;
      const Packet update = job_;
      const Clock::time_point deadline = jobDeadline_;  // the one send() waits for
      taken_ = seq;
      lock.unlock();
      Ack ack = io.vanished.empty() ? Ack::Positive : Ack::Unknown;  // a dead port answers nothing
      if (ack == Ack::Positive && !io.initialised) {
        ack = tally(exchange(encodeInit(reachstimChannelList()).value(), Command::Init, deadline));
        io.initialised = ack == Ack::Positive;
      }
      const bool updateSent = ack == Ack::Positive;
      if (updateSent) {
        ack = exchange(update, Command::Update, deadline);
      }
      {
        std::lock_guard answer(mutex_);
        // send() may have given up first; then its answer was "missing", and so is the count.
        if (abandoned_ >= seq) {
          ack = Ack::Unknown;
        }
        if (updateSent) {
          tally(ack);
        }
        answered_ = seq;
        answer_ = ack;
        // Anything but a positive acknowledgement: the device may still repeat old pulses.
        stopRequested_ = stopRequested_ || ack != Ack::Positive;
      }
      done_.notify_all();
    } else {
      lock.unlock();
      if (io.vanished.empty()) {
        drain();
      }
    }
    if (!io.vanished.empty() && port.isOpen()) {
      giveUp();
    }
    lock.lock();
  }
}

bool Rehastim1Stimulator::send(const MuscleArray& charge_uC) {
  if (!connected()) {
    return false;
  }
  std::array<ChannelPulse, kMuscleCount> pulses{};
  for (Muscle m : kAllMuscles) {
    auto pulse = pulseForCharge(charge_uC[index(m)], options_.max_charge_uC[index(m)]);
    if (!pulse) {
      refuse("refused " + std::string(name(m)) + ": " + pulse.error());
      return false;
    }
    pulses[static_cast<std::size_t>(channelOf(m) - 1)] = *pulse;
  }
  auto update = encodeUpdate(pulses);
  if (!update) {
    refuse(update.error());
    return false;
  }
  const auto deadline = Clock::now() + std::chrono::milliseconds(options_.ack_timeout_ms);
  std::unique_lock lock(mutex_);
  const std::uint64_t seq = ++posted_;
  job_ = *update;
  jobDeadline_ = deadline;
  wake_.notify_one();
  const bool answered =
      done_.wait_until(lock, deadline + kHandbackMargin, [&] { return answered_ >= seq || !connected(); });
  if (!answered) {
    abandoned_ = seq;  // the I/O thread counts it as missing, whatever still comes
  }
  const bool ok = answered && answered_ == seq && answer_ == Ack::Positive;
  lock.unlock();
  for (Muscle m : kAllMuscles) {
    lastSent_[index(m)] = pulses[static_cast<std::size_t>(channelOf(m) - 1)];
  }
  return ok;
}

void Rehastim1Stimulator::refuse(const std::string& why) {
  counters_.refused.fetch_add(1);
  {
    std::lock_guard lock(mutex_);
    problem_ = why;
    stopRequested_ = true;
  }
  wake_.notify_one();
}

void Rehastim1Stimulator::stopAll() {
  {
    std::lock_guard lock(mutex_);
    stopRequested_ = true;
  }
  wake_.notify_one();
}

std::string Rehastim1Stimulator::description() const {
  std::lock_guard lock(mutex_);
  std::string text = "RehaStim 1 on " + options_.port;
  if (!connected()) {
    text += ": disconnected";
  }
  if (!problem_.empty()) {
    text += " (" + problem_ + ")";
  }
  return text;
}

AckCounts Rehastim1Stimulator::counts() const {
  AckCounts c;
  c.sent = counters_.sent.load();
  c.acked = counters_.acked.load();
  c.nacked = counters_.nacked.load();
  c.missing = counters_.missing.load();
  c.stray = counters_.stray.load();
  c.stops = counters_.stops.load();
  c.refused = counters_.refused.load();
  return c;
}

}  // namespace reachstim::sciencemode1
