#include "devices/sciencemode4/rehamove3_stimulator.h"

#include "devices/sciencemode4/sm4_frame_finder.h"

#include <QLoggingCategory>
#include <QSerialPort>

#include <algorithm>
#include <functional>

namespace reachstim::sciencemode4 {

namespace {

Q_LOGGING_CATEGORY(lcSm4, "reachstim.sciencemode4")

using Clock = serial::IoClock;
using serial::msUntil;
constexpr auto kIdlePoll = std::chrono::milliseconds(50);
constexpr int kStopPoll_ms = 1;  // how often an acknowledgement wait looks for a stop request

// ScienceMode 4's line (docs/SCIENCEMODE.md 7.1).
const serial::SerialSettings kSm4Line{3000000, QSerialPort::Data8, QSerialPort::NoParity,
                                      QSerialPort::TwoStop, QSerialPort::HardwareControl};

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
  FrameFinder finder;
  int nextPacket = 0;
  bool initialised = false;  // Ml_init acknowledged and no Ml_stop since
  bool lastStopOk = true;    // the last Ml_stop was acknowledged (the device is known to be off)
  Clock::time_point keepaliveDue;
  std::uint64_t finderLosses = 0;  // skipped + rejected already counted
};

Rehamove3Stimulator::Rehamove3Stimulator(const Rehamove3Options& options)
    : options_(options), io_("RehaMove 3", options.port, lcSm4(), serial::IoThread::Sleeps::OnCondition) {}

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
  // The RehaMove 3 is an FTDI adapter; the P24 a ttyACM device, which has no latency timer (the log line
  // says which was found).
  if (std::string error =
          self->io_.start(kSm4Line, std::bind_front(&Rehamove3Stimulator::session, self.get()));
      !error.empty()) {
    return Error{error};
  }
  return self;
}

Rehamove3Stimulator::~Rehamove3Stimulator() {
  io_.stop();
}

void Rehamove3Stimulator::raiseFault(const std::string& message) {
  if (fault_.exchange(true, std::memory_order_acq_rel)) {
    return;  // the first report names the cause
  }
  qCWarning(lcSm4) << options_.port.c_str() << ":" << message.c_str();
  std::lock_guard lock(io_.mutex());
  io_.setProblem(message);
  running_ = false;
  io_.markStop();
}

void Rehamove3Stimulator::session(QSerialPort& port, std::promise<std::string>& opened) {
  Io io;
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
    return io_.portOk(port);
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
    if (!io_.writeBefore(port, bytes.data(), bytes.size(), deadline)) {
      return Reply::Missing;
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
      const int left = msUntil(deadline);
      if (left <= 0 || (command != Command::MlStop && io_.stopRequested())) {
        break;
      }
      if (!port.waitForReadyRead(std::min(left, kStopPoll_ms)) && !io_.portOk(port)) {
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

  io_.setConnected(true);
  port.clear();
  const Reply first = init(Clock::now() + std::chrono::milliseconds(options_.init_timeout_ms));
  if (first != Reply::Positive) {
    io_.setConnected(false);
    opened.set_value(options_.port + ": the RehaMove " +
                     (first == Reply::Negative ? "refused" : "did not acknowledge") +
                     " the mid level initialisation (is it switched on and in ScienceMode?)" +
                     (io_.vanished().empty() ? "" : "; " + io_.vanished()));
    return;
  }
  opened.set_value("");

  decltype(mailbox_)::Steps steps;
  steps.idle_wait = [&] {
    const auto untilKeepalive =
        std::chrono::duration_cast<std::chrono::milliseconds>(io.keepaliveDue - Clock::now());
    return io.initialised ? std::clamp(untilKeepalive, std::chrono::milliseconds(0), kIdlePoll) : kIdlePoll;
  };
  steps.stop = [&] {
    if (io_.vanished().empty()) {
      io.lastStopOk = exchange(
                          Command::MlStop, [](int pn) { return encodeMlStop(pn); }, Clock::now() + timeout) ==
                      Reply::Positive;
    }
    io.initialised = false;
    std::lock_guard lock(io_.mutex());
    running_ = false;
  };
  steps.exchange = [&](const Pulses& pulses, Clock::time_point deadline) {
    if (!io_.vanished().empty() || fault_.load()) {
      return Reply::Missing;
    }
    if (!io.initialised && allZero(pulses)) {
      return io.lastStopOk ? Reply::Positive : Reply::Missing;  // off already: nothing to send
    }
    const Reply reply = io.initialised ? Reply::Positive : init(deadline);
    if (reply != Reply::Positive) {
      return reply;
    }
    // send() checked every pulse (pulseForCharge keeps to pulseProblem's ranges).
    return exchange(
        Command::MlUpdate, [&](int pn) { return encodeReachstimUpdate(pn, pulses).value(); }, deadline);
  };
  steps.answered = [&](const Pulses& pulses, Reply& reply, bool abandoned) {
    const bool ok = reply == Reply::Positive && !abandoned && !fault_.load();
    running_ = ok;
    runningPulses_ = pulses;
    if (!ok && !fault_.load() && io_.vanished().empty()) {
      io_.markStop();  // the device may still run the old pulses
    }
    return ok;
  };
  steps.idle = [&] {
    if (io_.vanished().empty() && drain() && io.initialised && !fault_.load() &&
        Clock::now() >= io.keepaliveDue) {
      const Reply r = exchange(
          Command::MlGetCurrentData,
          [](int pn) { return encodeMlGetCurrentData(pn, DataSelection::ChannelStates); },
          Clock::now() + timeout);
      io.keepaliveDue = Clock::now() + std::chrono::milliseconds(options_.keepalive_ms);
      if (r != Reply::Positive && !fault_.load()) {
        std::lock_guard failed(io_.mutex());
        running_ = false;
        io_.markStop();
      }
    }
  };
  steps.give_up = [&] {
    io_.giveUp(port);
    {
      std::lock_guard lock(io_.mutex());
      if (!fault_.load()) {
        io_.setProblem(io_.vanished());
      }
      running_ = false;
      mailbox_.failAll();
    }
    mailbox_.notify();
  };
  mailbox_.serve(io_, port, steps);
}

bool Rehamove3Stimulator::send(const MuscleArray& charge_uC) {
  if (!connected() || deviceFault()) {
    return false;
  }
  Pulses pulses{};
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
  std::unique_lock lock(io_.mutex());
  if (running_ && runningPulses_ == pulses) {
    return true;  // nothing changed; the keep-alive keeps it running
  }
  return mailbox_.postAndWait(io_, lock, pulses, deadline);
}

void Rehamove3Stimulator::refuse(const std::string& why) {
  counters_.refused.fetch_add(1);
  {
    std::lock_guard lock(io_.mutex());
    if (!fault_.load()) {
      io_.setProblem(why);
    }
    running_ = false;
    io_.markStop();
  }
  io_.wake();
}

void Rehamove3Stimulator::stopAll() {
  io_.requestStop();
}

std::string Rehamove3Stimulator::description() const {
  return io_.describe();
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
