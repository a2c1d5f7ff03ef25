#include "devices/sciencemode4/rehamove3_stimulator.h"

#include "devices/sciencemode4/sm4_frame_finder.h"
#include "devices/serial/port_health.h"
#include "devices/serial/serial_latency.h"
#include "devices/serial/serial_settings.h"

#include <QLoggingCategory>
#include <QSerialPort>
#include <QThread>

#include <algorithm>

namespace reachstim::sciencemode4 {

namespace {

Q_LOGGING_CATEGORY(lcSm4, "reachstim.sciencemode4")

using Clock = std::chrono::steady_clock;
constexpr auto kHandbackMargin = std::chrono::milliseconds(2);
constexpr auto kIdlePoll = std::chrono::milliseconds(50);
constexpr int kStopPoll_ms = 1;  // how often an acknowledgement wait looks for a stop request

// ScienceMode 4's line (docs/SCIENCEMODE.md 7.1).
const serial::SerialSettings kSm4Line{3000000, QSerialPort::Data8, QSerialPort::NoParity,
                                      QSerialPort::TwoStop, QSerialPort::HardwareControl};

int remaining_ms(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::microseconds>(deadline - Clock::now()).count();
  return left <= 0 ? 0 : static_cast<int>((left + 999) / 1000);
}

enum class Reply { Positive, Negative, Missing };

constexpr const char* kMuscleWords[kMuscleCount] = {"biceps", "anterior deltoid", "posterior deltoid",
                                                    "medial deltoid"};

std::string channelWords(int channel) {
  std::string text = "channel " + std::to_string(channel);
  if (channel >= 1 && channel <= kReachstimChannels) {
    text += std::string(" (") + kMuscleWords[channel - 1] + ")";
  }
  return text;
}

// What the therapist reads when the device stopped for the patient side.
std::string faultMessage(std::uint8_t what, int channel, bool channelState) {
  const std::string where = channel > 0 ? " on " + channelWords(channel) : "";
  const bool electrode = channelState ? what == static_cast<std::uint8_t>(ChannelState::ElectrodeError)
                                      : what == static_cast<std::uint8_t>(ResultCode::ElectrodeError);
  const bool timeout = channelState ? what == static_cast<std::uint8_t>(ChannelState::Timeout)
                                    : what == static_cast<std::uint8_t>(ResultCode::PulseTimeoutError);
  if (electrode) {
    return "stimulation stopped: the stimulator reports an electrode problem" + where +
           "; check that the electrodes stick to the skin and their cables are plugged in";
  }
  if (timeout) {
    return "stimulation stopped: the stimulator could not deliver the pulses" + where +
           " in time (pulse timeout); check the electrodes and cables, then restart the stimulator";
  }
  return "stimulation stopped: the stimulator measured less current than set" + where +
         "; the electrode contact may be poor, check the electrodes and cables";
}

bool allZero(const std::array<Pulse, kReachstimChannels>& pulses) {
  return std::all_of(pulses.begin(), pulses.end(), [](const Pulse& p) { return p == Pulse{}; });
}

}  // namespace

// Everything only the I/O thread touches.
struct Rehamove3Stimulator::Io {
  QSerialPort* port = nullptr;
  FrameFinder finder;
  int nextPacket = 0;
  bool initialised = false;  // Ml_init acknowledged and no Ml_stop since
  bool lastStopOk = true;    // the last Ml_stop was acknowledged (the device is known to be off)
  Clock::time_point keepaliveDue;
  std::uint64_t finderLosses = 0;  // skipped + rejected already counted
  std::string vanished;
};

Rehamove3Stimulator::Rehamove3Stimulator(const Rehamove3Options& options) : options_(options) {}

Result<std::unique_ptr<Rehamove3Stimulator>> Rehamove3Stimulator::open(const Rehamove3Options& options) {
  if (options.port.empty()) {
    return Error{"RehaMove 3: no serial port given"};
  }
  if (options.ack_timeout_ms <= 0 || options.init_timeout_ms <= 0 || options.keepalive_ms <= 0) {
    return Error{"RehaMove 3: the timeouts and the keep-alive interval must be positive"};
  }
  if (options.keepalive_ms >= 2000) {
    qCWarning(lcSm4, "%s: a keep-alive every %d ms lets the device's 2 s watchdog stop the stimulation",
              options.port.c_str(), options.keepalive_ms);
  }
  std::unique_ptr<Rehamove3Stimulator> self(new Rehamove3Stimulator(options));
  std::promise<std::string> opened;
  std::future<std::string> result = opened.get_future();
  Rehamove3Stimulator* raw = self.get();
  self->thread_.reset(QThread::create([raw, &opened] {
    QSerialPort port;
    Io io;
    io.port = &port;
    if (std::string bad = serial::openConfigured(port, raw->options_.port, kSm4Line, lcSm4()); !bad.empty()) {
      opened.set_value(bad);
      return;
    }
    // The RehaMove 3 is an FTDI adapter; the P24 a ttyACM device, which has no latency timer (the line
    // says which was found).
    qCInfo(lcSm4) << raw->options_.port.c_str() << ":"
                  << serial::requestLowLatency(raw->options_.port, static_cast<int>(port.handle())).c_str();
    raw->ioLoop(io, opened);
  }));
  self->thread_->start();
  const std::string error = result.get();
  if (!error.empty()) {
    self->thread_->wait();
    return Error{"RehaMove 3: " + error};
  }
  return self;
}

Rehamove3Stimulator::~Rehamove3Stimulator() {
  if (thread_) {
    {
      std::lock_guard lock(mutex_);
      quit_ = true;
    }
    wake_.notify_all();
    thread_->wait();
  }
}

void Rehamove3Stimulator::raiseFault(const std::string& message) {
  if (fault_.exchange(true, std::memory_order_acq_rel)) {
    return;  // the first report names the cause
  }
  qCWarning(lcSm4) << options_.port.c_str() << ":" << message.c_str();
  std::lock_guard lock(mutex_);
  problem_ = message;
  running_ = false;
  stopRequested_ = true;
}

void Rehamove3Stimulator::ioLoop(Io& io, std::promise<std::string>& opened) {
  QSerialPort& port = *io.port;
  const auto portOk = [&]() {
    if (io.vanished.empty()) {
      io.vanished = serial::portVanished(port);
    }
    return io.vanished.empty();
  };
  const auto countLosses = [&]() {
    const std::uint64_t losses = io.finder.skipped() + io.finder.rejected();
    counters_.rejected.fetch_add(losses - io.finderLosses);
    io.finderLosses = losses;
  };
  // Looks at every valid frame for the device's reports of the patient side, whatever it answers.
  const auto inspect = [&](const Frame& frame) {
    if (frame.command == Command::MlGetCurrentDataAck) {
      if (auto states = decodeChannelStates(frame); states && states->result == 0) {
        for (int c = 0; c < kReachstimChannels; ++c) {
          if (states->state[c] != static_cast<std::uint8_t>(ChannelState::Ok)) {
            raiseFault(faultMessage(states->state[c], c + 1, true));
          }
        }
      }
    }
    if (auto ack = decodeAck(frame); ack && isDeviceFault(ack->result)) {
      raiseFault(faultMessage(ack->result, 0, false));
    }
  };
  // Feeds what waits on the line to the finder; returns the reply to (packet, command) if it came.
  const auto readFrames = [&](int packet, Command command, Reply* reply) {
    char buf[256];
    for (;;) {
      const qint64 n = port.read(buf, sizeof buf);
      if (n <= 0) {
        break;
      }
      io.finder.feed({reinterpret_cast<const std::uint8_t*>(buf), static_cast<std::size_t>(n)});
      while (auto frame = io.finder.take()) {
        inspect(*frame);
        const bool answer = reply != nullptr && *reply == Reply::Missing && frame->packet_number == packet &&
                            (frame->command == ackOf(command) || frame->command == Command::GeneralError ||
                             frame->command == Command::UnknownCommand);
        if (answer) {
          auto ack = decodeAck(*frame);
          *reply = ack && ack->result == 0 ? Reply::Positive : Reply::Negative;
          if (ack && ack->result != 0) {
            qCWarning(lcSm4) << options_.port.c_str() << ": command" << int(command)
                             << "refused:" << resultName(ack->result);
          }
        } else {
          counters_.stray.fetch_add(1);
        }
      }
    }
    countLosses();
  };
  const auto drain = [&]() {
    port.waitForReadyRead(0);
    readFrames(0, Command::GeneralError, nullptr);
    return portOk();
  };
  // One command and its acknowledgement before `deadline`. A stop request abandons the wait, unless this
  // is the stop.
  const auto exchange = [&](Command command, auto build, Clock::time_point deadline) {
    if (!drain()) {
      return Reply::Missing;
    }
    const int packet = io.nextPacket;
    io.nextPacket = (packet + 1) % kPacketNumberModulo;
    const Bytes bytes = build(packet);
    port.write(reinterpret_cast<const char*>(bytes.data()), static_cast<qint64>(bytes.size()));
    while (port.bytesToWrite() > 0 && remaining_ms(deadline) > 0) {
      if (!port.waitForBytesWritten(remaining_ms(deadline)) && !portOk()) {
        return Reply::Missing;
      }
    }
    counters_.sent.fetch_add(1);
    if (command == Command::MlStop) {
      counters_.stops.fetch_add(1);
    } else if (command == Command::MlUpdate) {
      counters_.updates.fetch_add(1);
    } else if (command == Command::MlGetCurrentData) {
      counters_.keepalives.fetch_add(1);
    }
    Reply reply = Reply::Missing;
    for (;;) {
      readFrames(packet, command, &reply);
      if (reply != Reply::Missing) {
        break;
      }
      const int left = remaining_ms(deadline);
      if (left <= 0 || (command != Command::MlStop && stopRequested_.load())) {
        break;
      }
      if (!port.waitForReadyRead(std::min(left, kStopPoll_ms)) && !portOk()) {
        break;
      }
    }
    (reply == Reply::Positive   ? counters_.acked
     : reply == Reply::Negative ? counters_.nacked
                                : counters_.missing)
        .fetch_add(1);
    return reply;
  };
  const auto timeout = std::chrono::milliseconds(options_.ack_timeout_ms);
  const auto init = [&](Clock::time_point deadline) {
    const Reply r = exchange(
        Command::MlInit, [](int pn) { return encodeMlInit(pn, true); }, deadline);
    io.initialised = r == Reply::Positive;
    io.keepaliveDue = Clock::now() + std::chrono::milliseconds(options_.keepalive_ms);
    return r;
  };
  const auto stop = [&]() {
    if (io.vanished.empty()) {
      io.lastStopOk = exchange(
                          Command::MlStop, [](int pn) { return encodeMlStop(pn); }, Clock::now() + timeout) ==
                      Reply::Positive;
    }
    io.initialised = false;
    std::lock_guard lock(mutex_);
    running_ = false;
  };
  const auto giveUp = [&]() {
    qCWarning(lcSm4) << options_.port.c_str() << ":" << io.vanished.c_str();
    port.close();
    std::lock_guard lock(mutex_);
    connected_.store(false, std::memory_order_release);
    if (!fault_.load()) {
      problem_ = io.vanished;
    }
    running_ = false;
    answered_ = posted_;
    answerOk_ = false;
    done_.notify_all();
  };

  connected_.store(true, std::memory_order_release);
  port.clear();
  const Reply first = init(Clock::now() + std::chrono::milliseconds(options_.init_timeout_ms));
  if (first != Reply::Positive) {
    connected_.store(false, std::memory_order_release);
    opened.set_value(options_.port + ": the RehaMove " +
                     (first == Reply::Negative ? "refused" : "did not acknowledge") +
                     " the mid level initialisation (is it switched on and in ScienceMode?)" +
                     (io.vanished.empty() ? "" : "; " + io.vanished));
    return;
  }
  opened.set_value("");

  std::unique_lock lock(mutex_);
  for (;;) {
    const auto untilKeepalive =
        std::chrono::duration_cast<std::chrono::milliseconds>(io.keepaliveDue - Clock::now());
    const auto wait =
        io.initialised ? std::clamp(untilKeepalive, std::chrono::milliseconds(0), kIdlePoll) : kIdlePoll;
    wake_.wait_for(lock, wait, [&] { return quit_ || stopRequested_.load() || posted_ > taken_; });
    if (quit_ || stopRequested_.load()) {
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
      const auto pulses = job_;
      const Clock::time_point deadline = jobDeadline_;
      taken_ = seq;
      lock.unlock();
      Reply reply = Reply::Missing;
      if (io.vanished.empty() && !fault_.load()) {
        if (!io.initialised && allZero(pulses)) {
          reply = io.lastStopOk ? Reply::Positive : Reply::Missing;  // off already: nothing to send
        } else {
          reply = io.initialised ? Reply::Positive : init(deadline);
          if (reply == Reply::Positive) {
            // send() checked every pulse (pulseForCharge keeps to pulseProblem's ranges).
            reply = exchange(
                Command::MlUpdate, [&](int pn) { return encodeReachstimUpdate(pn, pulses).value(); },
                deadline);
          }
        }
      }
      {
        std::lock_guard answer(mutex_);
        const bool ok = reply == Reply::Positive && abandoned_ < seq && !fault_.load();
        answered_ = seq;
        answerOk_ = ok;
        running_ = ok;
        runningPulses_ = pulses;
        if (!ok && !fault_.load() && io.vanished.empty()) {
          stopRequested_ = true;  // the device may still run the old pulses
        }
      }
      done_.notify_all();
    } else {
      lock.unlock();
      if (io.vanished.empty() && drain() && io.initialised && !fault_.load() &&
          Clock::now() >= io.keepaliveDue) {
        const Reply r = exchange(
            Command::MlGetCurrentData,
            [](int pn) { return encodeMlGetCurrentData(pn, DataSelection::ChannelStates); },
            Clock::now() + timeout);
        io.keepaliveDue = Clock::now() + std::chrono::milliseconds(options_.keepalive_ms);
        if (r != Reply::Positive && !fault_.load()) {
          std::lock_guard failed(mutex_);
          running_ = false;
          stopRequested_ = true;
        }
      }
    }
    if (!io.vanished.empty() && port.isOpen()) {
      giveUp();
    }
    lock.lock();
  }
}

bool Rehamove3Stimulator::send(const MuscleArray& charge_uC) {
  if (!connected() || deviceFault()) {
    return false;
  }
  std::array<Pulse, kReachstimChannels> pulses{};
  for (Muscle m : kAllMuscles) {
    auto pulse = pulseForCharge(charge_uC[index(m)], options_.max_charge_uC[index(m)]);
    if (!pulse) {
      refuse("refused " + std::string(name(m)) + ": " + pulse.error());
      return false;
    }
    pulses[static_cast<std::size_t>(channelOf(m) - 1)] = *pulse;
    lastSent_[index(m)] = *pulse;
  }
  const auto deadline = Clock::now() + std::chrono::milliseconds(options_.ack_timeout_ms);
  std::unique_lock lock(mutex_);
  if (running_ && runningPulses_ == pulses) {
    return true;  // nothing changed; the keep-alive keeps it running
  }
  const std::uint64_t seq = ++posted_;
  job_ = pulses;
  jobDeadline_ = deadline;
  wake_.notify_one();
  const bool answered =
      done_.wait_until(lock, deadline + kHandbackMargin, [&] { return answered_ >= seq || !connected(); });
  if (!answered) {
    abandoned_ = seq;
  }
  return answered && answered_ == seq && answerOk_;
}

void Rehamove3Stimulator::refuse(const std::string& why) {
  counters_.refused.fetch_add(1);
  {
    std::lock_guard lock(mutex_);
    if (!fault_.load()) {
      problem_ = why;
    }
    running_ = false;
    stopRequested_ = true;
  }
  wake_.notify_one();
}

void Rehamove3Stimulator::stopAll() {
  {
    std::lock_guard lock(mutex_);
    stopRequested_ = true;
  }
  wake_.notify_one();
}

std::string Rehamove3Stimulator::description() const {
  std::lock_guard lock(mutex_);
  std::string text = "RehaMove 3 on " + options_.port;
  if (!connected()) {
    text += ": disconnected";
  }
  if (!problem_.empty()) {
    text += " (" + problem_ + ")";
  }
  return text;
}

AckCounts Rehamove3Stimulator::counts() const {
  AckCounts c;
  c.sent = counters_.sent.load();
  c.acked = counters_.acked.load();
  c.nacked = counters_.nacked.load();
  c.missing = counters_.missing.load();
  c.stray = counters_.stray.load();
  c.rejected = counters_.rejected.load();
  c.updates = counters_.updates.load();
  c.keepalives = counters_.keepalives.load();
  c.stops = counters_.stops.load();
  c.refused = counters_.refused.load();
  return c;
}

}  // namespace reachstim::sciencemode4
