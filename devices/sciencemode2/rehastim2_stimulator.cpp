#include "devices/sciencemode2/rehastim2_stimulator.h"

#include <QLoggingCategory>
#include <QSerialPort>

#include <algorithm>
#include <bitset>
#include <chrono>
#include <functional>
#include <optional>
#include <vector>

namespace reachstim::sciencemode2 {

namespace {

Q_LOGGING_CATEGORY(lcSm2, "reachstim.sciencemode2")

using Clock = serial::IoClock;
using std::chrono::milliseconds;
// The longest an idle I/O thread sleeps before it looks at its clocks again.
constexpr milliseconds kIdleWait{50};
// Writing one frame (at most 130 bytes, 3 ms at 460800 baud) must not take longer than this.
constexpr milliseconds kWriteTimeout{50};

// ScienceMode 2's line (docs/SCIENCEMODE.md 6.1).
const serial::SerialSettings kSm2Line{460800, QSerialPort::Data8, QSerialPort::EvenParity,
                                      QSerialPort::OneStop, QSerialPort::NoFlowControl};

milliseconds until(Clock::time_point t) {
  return std::max(milliseconds(0), std::chrono::ceil<milliseconds>(t - Clock::now()));
}

}  // namespace

// Everything only the I/O thread touches.
class Rehastim2Stimulator::Io {
 public:
  Io(Rehastim2Stimulator& owner, QSerialPort& port) : s_(owner), io_(owner.io_), port_(port) {
    outstanding_.reserve(64);
    frames_.reserve(16);
  }

  // Waits for the device's Init, answers it and initialises the channel list. "" or what failed.
  std::string handshake();
  // Serves the mailbox until quit, then sends Stop and closes the port.
  void serve();

 private:
  struct Outstanding {
    std::uint8_t number = 0;
    Command command = Command::Init;
    Clock::time_point deadline;
  };

  std::uint8_t nextNumber() { return number_++; }  // wraps at 256, as the one-byte field does
  bool write(const Bytes& frame);
  bool sendTracked(Command command, const Bytes& frame, std::uint8_t number);
  void sendInit();
  void sendUpdate(const std::array<ChannelPulse, kMuscleCount>& pulses);
  void sendStop();
  void sendWatchdog();
  // Sleeps until the port has bytes, the next deadline or a wake-up, then handles what arrived and
  // what timed out.
  void pump(milliseconds longest);
  void process(const Frame& frame);
  void answered(const DevicePacket& packet);
  void failed(Command command);
  void fault(const std::string& what);
  void giveUp();
  bool waitingFor(Command command) const {
    return std::any_of(outstanding_.begin(), outstanding_.end(),
                       [&](const Outstanding& o) { return o.command == command; });
  }

  Rehastim2Stimulator& s_;
  serial::IoThread& io_;
  QSerialPort& port_;
  FrameFinder finder_;
  std::vector<Frame> frames_;
  std::vector<Outstanding> outstanding_;
  std::bitset<256> missed_;  // packet numbers counted missing, so that their late answers are told apart
  std::uint8_t number_ = 0;
  bool sessionOpen_ = false;  // the handshake is over
  bool deviceInit_ = false;   // an Init came during the handshake
  int deviceVersion_ = 0;
  bool listInitialised_ = false;
  int initNumber_ = -1;  // the initialisation no Stop has followed yet, if any
  std::optional<std::array<ChannelPulse, kMuscleCount>> pending_;  // waits for the list's initialisation
  Clock::time_point lastWrite_ = Clock::now();
  bool awaiting_ = false;  // a command went out since the device's last valid packet
  Clock::time_point awaitingSince_;
};

bool Rehastim2Stimulator::Io::write(const Bytes& frame) {
  if (!io_.vanished().empty() ||
      !io_.writeBefore(port_, frame.data(), frame.size(), Clock::now() + kWriteTimeout)) {
    return false;
  }
  if (port_.bytesToWrite() > 0) {
    io_.setVanished("the port vanished: writing stalled");
  }
  lastWrite_ = Clock::now();
  return io_.vanished().empty();
}

bool Rehastim2Stimulator::Io::sendTracked(Command command, const Bytes& frame, std::uint8_t number) {
  if (!write(frame)) {
    return false;
  }
  s_.counters_.sent.fetch_add(1);
  missed_.reset(number);
  outstanding_.push_back({number, command, Clock::now() + milliseconds(s_.options_.ack_timeout_ms)});
  if (!awaiting_) {
    awaiting_ = true;
    awaitingSince_ = lastWrite_;
  }
  return true;
}

void Rehastim2Stimulator::Io::sendInit() {
  const std::uint8_t n = nextNumber();
  initNumber_ = n;
  sendTracked(Command::InitChannelListMode, encodeInitChannelListMode(n, reachstimChannelList()).value(), n);
}

void Rehastim2Stimulator::Io::sendUpdate(const std::array<ChannelPulse, kMuscleCount>& pulses) {
  const std::uint8_t n = nextNumber();
  auto frame = encodeStartChannelListMode(n, pulses);  // validated by send(); a refusal here is a bug
  if (!frame) {
    s_.refuse(frame.error());
    return;
  }
  sendTracked(Command::StartChannelListMode, *frame, n);
}

void Rehastim2Stimulator::Io::sendStop() {
  const std::uint8_t n = nextNumber();
  pending_.reset();
  listInitialised_ = false;
  initNumber_ = -1;  // an initialisation still unanswered is void once the Stop is behind it
  if (sendTracked(Command::StopChannelListMode, encodeStopChannelListMode(n), n)) {
    s_.counters_.stops.fetch_add(1);
  }
}

void Rehastim2Stimulator::Io::sendWatchdog() {
  if (write(encodeWatchdog(nextNumber()))) {
    s_.counters_.watchdogs.fetch_add(1);
  }
}

void Rehastim2Stimulator::Io::pump(milliseconds longest) {
  auto next = Clock::now() + longest;
  for (const Outstanding& o : outstanding_) {
    next = std::min(next, o.deadline);
  }
  if (awaiting_) {
    next = std::min(next, awaitingSince_ + milliseconds(s_.options_.device_silence_ms));
  }
  const int fd = port_.isOpen() ? static_cast<int>(port_.handle()) : -1;
  if (io_.waiter().wait(fd, until(next)) && fd >= 0) {
    port_.waitForReadyRead(0);
  }
  if (port_.isOpen() && io_.portOk(port_)) {
    const QByteArray bytes = port_.readAll();
    frames_.clear();
    finder_.feed(
        {reinterpret_cast<const std::uint8_t*>(bytes.constData()), static_cast<std::size_t>(bytes.size())},
        frames_);
    s_.counters_.garbage.store(finder_.garbageBytes());
    s_.counters_.bad_frames.store(finder_.badFrames());
    for (const Frame& f : frames_) {
      process(f);
    }
  }
  const auto now = Clock::now();
  for (std::size_t i = 0; i < outstanding_.size();) {
    if (outstanding_[i].deadline <= now) {
      const Outstanding o = outstanding_[i];
      outstanding_.erase(outstanding_.begin() + static_cast<std::ptrdiff_t>(i));
      s_.counters_.missing.fetch_add(1);
      missed_.set(o.number);
      failed(o.command);
    } else {
      ++i;
    }
  }
  if (awaiting_ && io_.vanished().empty() &&
      now - awaitingSince_ >= milliseconds(s_.options_.device_silence_ms)) {
    io_.setVanished("the device stopped answering (no valid packet for " +
                    std::to_string(s_.options_.device_silence_ms) + " ms)");
  }
}

void Rehastim2Stimulator::Io::process(const Frame& frame) {
  awaiting_ = false;  // any valid packet shows the device is there
  auto decoded = decodeDevicePacket(frame);
  if (!decoded) {
    s_.counters_.stray.fetch_add(1);
    return;
  }
  const DevicePacket& packet = *decoded;
  switch (packet.kind) {
    case DevicePacket::Kind::Init:
      s_.counters_.device_inits.fetch_add(1);
      // Answered always (the device repeats it every 500 ms until it is), with its own packet number.
      write(encodeInitAck(packet.number,
                          packet.version == kInitProtocolVersion ? kResultOk : kResultIncompatible));
      if (sessionOpen_) {
        listInitialised_ = false;
        fault("the device restarted (its watchdog expired) and stopped stimulating");
      } else {
        deviceInit_ = true;
        deviceVersion_ = packet.version;
      }
      return;
    case DevicePacket::Kind::StimulationError:
      listInitialised_ = false;
      fault(stimulationErrorText(packet.result));
      return;
    case DevicePacket::Kind::Ack:
    case DevicePacket::Kind::UnknownCommand:
      answered(packet);
      return;
    case DevicePacket::Kind::Other:
      s_.counters_.stray.fetch_add(1);
      return;
  }
}

void Rehastim2Stimulator::Io::answered(const DevicePacket& packet) {
  const auto it = std::find_if(outstanding_.begin(), outstanding_.end(),
                               [&](const Outstanding& o) { return o.number == packet.number; });
  if (it == outstanding_.end()) {
    if (missed_.test(packet.number)) {
      missed_.reset(packet.number);
      s_.counters_.late.fetch_add(1);
    } else {
      s_.counters_.stray.fetch_add(1);
    }
    return;
  }
  const Command command = it->command;
  outstanding_.erase(it);
  const bool positive =
      packet.kind == DevicePacket::Kind::Ack && packet.acknowledges == command && packet.result == kResultOk;
  if (!positive) {
    s_.counters_.nacked.fetch_add(1);
    qCWarning(lcSm2) << s_.options_.port.c_str() << ": command" << int(command) << "answered"
                     << resultText(packet.result);
    failed(command);
    return;
  }
  s_.counters_.acked.fetch_add(1);
  if (command == Command::InitChannelListMode) {
    listInitialised_ = packet.number == initNumber_;
  } else if (command == Command::StartChannelListMode) {
    s_.healthy_.store(true, std::memory_order_release);
  }
}

void Rehastim2Stimulator::Io::failed(Command command) {
  s_.healthy_.store(false, std::memory_order_release);
  if (command == Command::StopChannelListMode) {
    return;  // a second Stop would fare no better; the next update initialises again anyway
  }
  // The device may keep repeating the last pulses it accepted: stop it.
  sendStop();
}

void Rehastim2Stimulator::Io::fault(const std::string& what) {
  s_.healthy_.store(false, std::memory_order_release);
  pending_.reset();
  if (s_.faulted_.exchange(true)) {
    return;
  }
  qCWarning(lcSm2) << s_.options_.port.c_str() << ":" << what.c_str();
  std::lock_guard lock(io_.mutex());
  s_.fault_ = what;
}

void Rehastim2Stimulator::Io::giveUp() {
  io_.giveUp(port_);
  outstanding_.clear();
  awaiting_ = false;
  s_.healthy_.store(false, std::memory_order_release);
  std::lock_guard lock(io_.mutex());
  io_.setProblem(io_.vanished());
}

std::string Rehastim2Stimulator::Io::handshake() {
  const auto initDeadline = Clock::now() + milliseconds(s_.options_.init_timeout_ms);
  while (!deviceInit_ && io_.vanished().empty() && Clock::now() < initDeadline) {
    pump(until(initDeadline));
  }
  if (!io_.vanished().empty()) {
    return io_.vanished();
  }
  if (!deviceInit_) {
    return "no Init from the RehaStim 2 within " + std::to_string(s_.options_.init_timeout_ms) +
           " ms (is it switched on and connected?)";
  }
  if (deviceVersion_ != kInitProtocolVersion) {
    return "the RehaStim 2 speaks protocol version " + std::to_string(deviceVersion_) + ", not 1";
  }
  sendInit();
  while (waitingFor(Command::InitChannelListMode) && io_.vanished().empty()) {
    pump(kIdleWait);
  }
  if (!listInitialised_) {
    return std::string("the RehaStim 2 ") +
           (s_.counters_.nacked.load() > 0 ? "refused" : "did not acknowledge") +
           " the channel list initialisation" + (io_.vanished().empty() ? "" : "; " + io_.vanished());
  }
  sessionOpen_ = true;
  return "";
}

void Rehastim2Stimulator::Io::serve() {
  const milliseconds keepalive(s_.options_.keepalive_ms);
  for (;;) {
    bool stop = false;
    bool quit = false;
    std::optional<std::array<ChannelPulse, kMuscleCount>> job;
    {
      std::lock_guard lock(io_.mutex());
      quit = io_.quitting();
      stop = io_.takeStop() || quit;
      if (s_.hasJob_) {
        job = s_.job_;  // posted after the last stop request (which drops any older job)
        s_.hasJob_ = false;
      }
    }
    if (io_.vanished().empty()) {
      if (stop) {
        sendStop();
      }
      if (job) {
        pending_ = job;  // a newer update replaces one still waiting for the initialisation
      }
      if (quit) {
        const auto deadline = Clock::now() + milliseconds(s_.options_.ack_timeout_ms);
        while (waitingFor(Command::StopChannelListMode) && io_.vanished().empty() &&
               Clock::now() < deadline) {
          pump(until(deadline));
        }
        return;
      }
      if (pending_ && s_.faulted()) {
        pending_.reset();  // the device stopped by itself: nothing more goes out until reopened
      }
      if (pending_ && listInitialised_) {
        sendUpdate(*pending_);
        pending_.reset();
      } else if (pending_ && !waitingFor(Command::InitChannelListMode)) {
        sendInit();
      }
      if (Clock::now() - lastWrite_ >= keepalive) {
        sendWatchdog();
      }
    } else if (quit) {
      return;
    }
    pump(io_.vanished().empty() ? std::min(kIdleWait, until(lastWrite_ + keepalive)) : kIdleWait);
    if (!io_.vanished().empty() && port_.isOpen()) {
      giveUp();
    }
  }
}

Rehastim2Stimulator::Rehastim2Stimulator(const Rehastim2Options& options)
    : options_(options), io_("RehaStim 2", options.port, lcSm2(), serial::IoThread::Sleeps::OnPort) {}

Result<std::unique_ptr<Rehastim2Stimulator>> Rehastim2Stimulator::open(const Rehastim2Options& options) {
  if (options.port.empty()) {
    return Error{"RehaStim 2: no serial port given"};
  }
  if (options.ack_timeout_ms <= 0 || options.init_timeout_ms <= 0 || options.keepalive_ms <= 0 ||
      options.device_silence_ms <= 0) {
    return Error{"RehaStim 2: the timeouts must be positive"};
  }
  std::unique_ptr<Rehastim2Stimulator> self(new Rehastim2Stimulator(options));
  if (std::string error =
          self->io_.start(kSm2Line, std::bind_front(&Rehastim2Stimulator::session, self.get()));
      !error.empty()) {
    return Error{error};
  }
  return self;
}

void Rehastim2Stimulator::session(QSerialPort& port, std::promise<std::string>& opened) {
  port.clear();
  Io io(*this, port);
  io_.setConnected(true);
  if (std::string bad = io.handshake(); !bad.empty()) {
    io_.setConnected(false);
    opened.set_value(options_.port + ": " + bad);
    return;
  }
  opened.set_value("");
  io.serve();
}

Rehastim2Stimulator::~Rehastim2Stimulator() {
  io_.stop();
}

bool Rehastim2Stimulator::send(const MuscleArray& charge_uC) {
  if (!connected() || faulted()) {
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
  {
    std::lock_guard lock(io_.mutex());
    job_ = pulses;
    hasJob_ = true;
  }
  io_.wake();
  for (Muscle m : kAllMuscles) {
    lastSent_[index(m)] = pulses[static_cast<std::size_t>(channelOf(m) - 1)];
  }
  return healthy_.load(std::memory_order_acquire);
}

void Rehastim2Stimulator::refuse(const std::string& why) {
  counters_.refused.fetch_add(1);
  {
    std::lock_guard lock(io_.mutex());
    io_.setProblem(why);
    io_.markStop();
    hasJob_ = false;
  }
  io_.wake();
}

void Rehastim2Stimulator::stopAll() {
  {
    std::lock_guard lock(io_.mutex());
    io_.markStop();
    hasJob_ = false;  // an update not yet on the wire must not follow the Stop
  }
  io_.wake();
}

std::string Rehastim2Stimulator::description() const {
  {
    std::lock_guard lock(io_.mutex());
    if (!fault_.empty()) {
      return "RehaStim 2: " + fault_ + " (" + options_.port + (connected() ? "" : ", disconnected") + ")";
    }
  }
  return io_.describe();
}

Sm2Counts Rehastim2Stimulator::counts() const {
  Sm2Counts c;
  c.sent = counters_.sent.load();
  c.acked = counters_.acked.load();
  c.nacked = counters_.nacked.load();
  c.missing = counters_.missing.load();
  c.late = counters_.late.load();
  c.stray = counters_.stray.load();
  c.bad_frames = counters_.bad_frames.load();
  c.garbage = counters_.garbage.load();
  c.watchdogs = counters_.watchdogs.load();
  c.device_inits = counters_.device_inits.load();
  c.stops = counters_.stops.load();
  c.refused = counters_.refused.load();
  return c;
}

}  // namespace reachstim::sciencemode2
