#include "devices/sciencemode1/rehastim1_stimulator.h"

#include <QLoggingCategory>
#include <QSerialPort>

#include <chrono>
#include <functional>

namespace reachstim::sciencemode1 {

namespace {

Q_LOGGING_CATEGORY(lcSm1, "reachstim.sciencemode1")

using Clock = serial::IoClock;
using serial::msUntil;
// How often an idle I/O thread looks at the port (stray bytes, a vanished device).
constexpr auto kIdlePoll = std::chrono::milliseconds(50);

// ScienceMode 1's line (docs/SCIENCEMODE.md 5.1).
const serial::SerialSettings kSm1Line{115200, QSerialPort::Data8, QSerialPort::NoParity, QSerialPort::TwoStop,
                                      QSerialPort::HardwareControl};

}  // namespace

Rehastim1Stimulator::Rehastim1Stimulator(const Rehastim1Options& options)
    : options_(options), io_("RehaStim 1", options.port, lcSm1(), serial::IoThread::Sleeps::OnCondition) {}

Result<std::unique_ptr<Rehastim1Stimulator>> Rehastim1Stimulator::open(const Rehastim1Options& options) {
  if (options.port.empty()) {
    return Error{"RehaStim 1: no serial port given"};
  }
  if (options.ack_timeout_ms <= 0 || options.init_timeout_ms <= 0) {
    return Error{"RehaStim 1: the acknowledgement timeouts must be positive"};
  }
  std::unique_ptr<Rehastim1Stimulator> self(new Rehastim1Stimulator(options));
  if (std::string error =
          self->io_.start(kSm1Line, std::bind_front(&Rehastim1Stimulator::session, self.get()));
      !error.empty()) {
    return Error{error};
  }
  return self;
}

Rehastim1Stimulator::~Rehastim1Stimulator() {
  io_.stop();
}

void Rehastim1Stimulator::session(QSerialPort& port, std::promise<std::string>& opened) {
  bool initialised = false;

  // Reads whatever waits on the line; none of it answers anything we are about to send.
  const auto drain = [&]() {
    port.waitForReadyRead(0);
    char c = 0;
    while (port.getChar(&c)) {
      counters_.stray.fetch_add(1);
    }
    return io_.portOk(port);
  };
  // One command and its acknowledgement, all before `deadline`.
  const auto exchange = [&](const Packet& packet, Command command, Clock::time_point deadline) {
    if (!drain() || !io_.writeBefore(port, packet.bytes.data(), packet.size, deadline)) {
      return Ack::Unknown;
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
      const int left = msUntil(deadline);
      if (left <= 0 || (!port.waitForReadyRead(left) && !io_.portOk(port))) {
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

  // The first initialisation decides whether open() succeeds.
  io_.setConnected(true);
  port.clear();
  const Ack first = tally(exchange(encodeInit(reachstimChannelList()).value(), Command::Init,
                                   Clock::now() + std::chrono::milliseconds(options_.init_timeout_ms)));
  if (first != Ack::Positive) {
    io_.setConnected(false);
    opened.set_value(options_.port + ": the RehaStim " +
                     (first == Ack::Negative ? "refused" : "did not acknowledge") +
                     " the channel list initialisation (is ScienceMode started on the device?)" +
                     (io_.vanished().empty() ? "" : "; " + io_.vanished()));
    return;
  }
  initialised = true;
  opened.set_value("");

  decltype(mailbox_)::Steps steps;
  steps.idle_wait = [] { return kIdlePoll; };
  steps.stop = [&] {
    if (io_.vanished().empty()) {
      tally(exchange(encodeStop(), Command::Stop, Clock::now() + timeout));
      initialised = false;
    }
  };
  steps.exchange = [&](const Packet& update, Clock::time_point deadline) {
    Outcome out;
    out.ack = io_.vanished().empty() ? Ack::Positive : Ack::Unknown;  // a dead port answers nothing
    if (out.ack == Ack::Positive && !initialised) {
      out.ack = tally(exchange(encodeInit(reachstimChannelList()).value(), Command::Init, deadline));
      initialised = out.ack == Ack::Positive;
    }
    out.update_sent = out.ack == Ack::Positive;
    if (out.update_sent) {
      out.ack = exchange(update, Command::Update, deadline);
    }
    return out;
  };
  steps.answered = [&](const Packet&, Outcome& out, bool abandoned) {
    // send() may have given up first; then its answer was "missing", and so is the count.
    if (abandoned) {
      out.ack = Ack::Unknown;
    }
    if (out.update_sent) {
      tally(out.ack);
    }
    // Anything but a positive acknowledgement: the device may still repeat old pulses.
    if (out.ack != Ack::Positive) {
      io_.markStop();
    }
    return out.ack == Ack::Positive;
  };
  steps.idle = [&] {
    if (io_.vanished().empty()) {
      drain();
    }
  };
  steps.give_up = [&] {
    io_.giveUp(port);
    {
      std::lock_guard lock(io_.mutex());
      io_.setProblem(io_.vanished());
      mailbox_.failAll();
    }
    mailbox_.notify();
  };
  mailbox_.serve(io_, port, steps);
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
  std::unique_lock lock(io_.mutex());
  const bool ok = mailbox_.postAndWait(io_, lock, *update, deadline);
  lock.unlock();
  for (Muscle m : kAllMuscles) {
    lastSent_[index(m)] = pulses[static_cast<std::size_t>(channelOf(m) - 1)];
  }
  return ok;
}

void Rehastim1Stimulator::refuse(const std::string& why) {
  counters_.refused.fetch_add(1);
  {
    std::lock_guard lock(io_.mutex());
    io_.setProblem(why);
    io_.markStop();
  }
  io_.wake();
}

void Rehastim1Stimulator::stopAll() {
  io_.requestStop();
}

std::string Rehastim1Stimulator::description() const {
  return io_.describe();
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
