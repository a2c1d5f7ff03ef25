#include "app/emulator/patient_emulator.h"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <sched.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>

namespace reachstim::emulator {

namespace {

constexpr std::uint64_t kStep_us = 4'000;          // the patient's physics step (VirtualPatientOptions)
constexpr std::uint64_t kMaxCatchUp_us = 200'000;  // a longer stall is skipped, not replayed
constexpr int kRealtimePriority = 70;  // below the host's 25 Hz tick (80) when both run on one machine
constexpr std::uint64_t kSilentLine_us = 1'000'000;  // nobody has read the board's line for this long

// Non-blocking: a line nobody reads loses what does not fit, as a UART would.
bool writeSome(int fd, std::span<const std::uint8_t> bytes) {
  return ::write(fd, bytes.data(), bytes.size()) == static_cast<ssize_t>(bytes.size());
}

Result<bool> writeLink(const std::filesystem::path& dir, const char* name, const std::string& target) {
  const std::filesystem::path file = dir / name;
  const std::filesystem::path temporary = dir / (std::string(".") + name + ".tmp");
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << target << '\n';
    if (!out.flush()) {
      return Error{"cannot write '" + temporary.string() + "'"};
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, file, error);
  if (error) {
    return Error{"cannot write '" + file.string() + "': " + error.message()};
  }
  return true;
}

}  // namespace

Result<std::unique_ptr<PatientEmulator>> PatientEmulator::create(const sim::SubjectParams& subject) {
  auto patient = sim::VirtualPatient::create(subject);
  if (!patient) {
    return Error{"virtual patient " + subject.name + ": " + patient.error()};
  }
  std::unique_ptr<PatientEmulator> emulator(new PatientEmulator(std::move(patient.value())));
  for (serial::PseudoTerminal* t : {&emulator->stimulator_, &emulator->board_}) {
    auto opened = serial::PseudoTerminal::open();
    if (!opened) {
      return Error{opened.error()};
    }
    *t = std::move(opened.value());
  }
  return emulator;
}

PatientEmulator::PatientEmulator(std::unique_ptr<sim::VirtualPatient> patient)
    : patient_(std::move(patient)),
      hardware_(*patient_),
      board_logic_(hardware_, exoboard::BoardOptions{}, [this](std::span<const std::uint8_t> bytes) {
        if (!writeSome(board_.master(), bytes)) {
          board_logic_.countTxDrop();
        }
      }) {}

PatientEmulator::~PatientEmulator() {
  stop();
}

Result<bool> PatientEmulator::writeLinks(const std::filesystem::path& dir) const {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    return Error{"cannot create the links folder '" + dir.string() + "': " + error.message()};
  }
  if (auto ok = writeLink(dir, kStimulatorLink, stimulator_.path()); !ok) {
    return ok;
  }
  return writeLink(dir, kExoBoardLink, board_.path());
}

void PatientEmulator::start() {
  if (running_.exchange(true)) {
    return;
  }
  started_ = false;
  epoch_ns_ = std::chrono::duration_cast<std::chrono::nanoseconds>(
                  std::chrono::steady_clock::now().time_since_epoch())
                  .count();
  thread_ = std::thread([this] { run(); });
  // The scheduling is known once the thread has tried it.
  std::unique_lock lock(mutex_);
  startedCondition_.wait(lock, [this] { return started_; });
}

void PatientEmulator::stop() {
  running_ = false;
  if (thread_.joinable()) {
    thread_.join();
  }
}

EmulatorCounters PatientEmulator::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

std::uint64_t PatientEmulator::now_us() const {
  const std::int64_t now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                  std::chrono::steady_clock::now().time_since_epoch())
                                  .count();
  return static_cast<std::uint64_t>((now_ns - epoch_ns_) / 1000);
}

void PatientEmulator::run() {
  // A device answers on its own time, whatever the host machine does: SCHED_FIFO when allowed (root,
  // CAP_SYS_NICE or RLIMIT_RTPRIO), else the default scheduling and realtimeGranted() says so.
  sched_param param{};
  param.sched_priority = kRealtimePriority;
  const bool granted = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) == 0;
  {
    std::lock_guard lock(mutex_);
    realtime_ = granted;
    started_ = true;
  }
  startedCondition_.notify_all();
  board_logic_.start(now_us());  // power-up: all brakes locked, Hello
  std::uint64_t physics_us = 0;  // wall time the patient has been advanced to
  std::uint64_t lastFlush_us = 0;
  EmulatorCounters local;
  while (running_) {
    std::uint64_t now = now_us();
    const std::uint64_t deadline = std::min(physics_us + kStep_us, board_logic_.nextDeadline_us());
    const std::uint64_t wait_us = deadline > now ? std::min<std::uint64_t>(deadline - now, 10'000) : 0;
    std::array<pollfd, 2> fds{pollfd{stimulator_.master(), POLLIN, 0}, pollfd{board_.master(), POLLIN, 0}};
    const timespec timeout{0, static_cast<long>(wait_us * 1000)};
    const int ready = ::ppoll(fds.data(), fds.size(), &timeout, nullptr);
    const std::uint64_t woke = now_us();
    if (ready == 0 && woke > now + wait_us) {
      local.latest_wake_us =
          std::max<long long>(local.latest_wake_us, static_cast<long long>(woke - now - wait_us));
    }
    if (ready > 0) {
      if (fds[0].revents & POLLIN) {
        serveStimulator();
      }
      if (fds[1].revents & POLLIN) {
        serveBoard(now_us());
      }
    }
    now = now_us();
    // Physics follows the wall clock in whole steps; after a long stall the lost time is skipped.
    if (now > physics_us + kMaxCatchUp_us) {
      local.steps_dropped += static_cast<long long>((now - physics_us - kStep_us) / kStep_us);
      physics_us = now - (now - physics_us) % kStep_us;
    }
    while (physics_us + kStep_us <= now) {
      patient_->advance(static_cast<double>(kStep_us) * 1e-6);
      physics_us += kStep_us;
      ++local.physics_steps;
    }
    board_logic_.poll(now);  // the 100 Hz sample (an encoder read of the patient) and the host watchdog
    // A line nobody reads keeps nothing: a host that opens the board's port later sees fresh samples.
    if (now - lastHostByte_us_ > kSilentLine_us && now - lastFlush_us > kSilentLine_us) {
      ::tcflush(board_.slave(), TCIFLUSH);
      lastFlush_us = now;
    }
    local.longest_pass_us =
        std::max<long long>(local.longest_pass_us, static_cast<long long>(now_us() - woke));
    const exoboard::BoardCounters& board = board_logic_.counters();
    local.sm1_commands = device_.counters().commands;
    local.sm1_refused = device_.counters().refused;
    local.board_samples = static_cast<long long>(board.samples_sent);
    local.board_host_timeouts = static_cast<long long>(board.host_timeouts);
    std::lock_guard lock(mutex_);
    counters_ = local;
  }
}

void PatientEmulator::serveStimulator() {
  std::array<std::uint8_t, 256> buffer{};
  const ssize_t got = ::read(stimulator_.master(), buffer.data(), buffer.size());
  if (got <= 0) {
    return;
  }
  device_.receive({buffer.data(), static_cast<std::size_t>(got)},
                  [this](const sciencemode1::Sm1Device::Received& r) {
                    writeSome(stimulator_.master(), std::span<const std::uint8_t>(&r.ack, 1));
                  });
  // What the device delivers now, every period until the next accepted update or Stop.
  MuscleArray charge_uC{};
  for (Muscle m : kAllMuscles) {
    const auto channel = static_cast<std::size_t>(sciencemode1::channelOf(m) - 1);
    charge_uC[index(m)] = sciencemode1::chargeOf(device_.output()[channel]);
  }
  if (charge_uC != patient_->appliedCharge()) {
    patient_->send(charge_uC);
  }
}

void PatientEmulator::serveBoard(std::uint64_t now_us) {
  std::array<std::uint8_t, 256> buffer{};
  const ssize_t got = ::read(board_.master(), buffer.data(), buffer.size());
  if (got > 0) {
    lastHostByte_us_ = now_us;
    board_logic_.receive({buffer.data(), static_cast<std::size_t>(got)}, now_us);
  }
}

}  // namespace reachstim::emulator
