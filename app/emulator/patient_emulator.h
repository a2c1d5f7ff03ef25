#pragma once
// The virtual patient behind the real protocols (`reachstim-cli emulate`): a RehaStim 1 speaking
// ScienceMode 1 and the exoskeleton board of docs/EXOBOARD_PROTOCOL.md, each on its own pseudo-terminal,
// on the wall clock. What the stimulator device accepts (devices/sciencemode1/sm1_device.h) drives the
// patient's muscles: each channel's pulse width x current is the charge it delivers (the inverse of the
// paper 2.3 split), repeated every period until Stop, as the device does; the board side
// (devices/exo_board/exoboard_board.h BoardLogic) streams the patient's encoder angles at 100 Hz, applies
// the brake commands and locks every brake when the host has been silent for 100 ms.
//
// Threads: the VirtualPatient is not thread-safe, so ONE world thread owns it and everything that touches
// it: it polls both pseudo-terminals, answers SM1 commands, runs the board logic (whose encoder reads and
// brake drives are calls into the patient) and advances the physics by whole 4 ms steps to the wall
// clock. Nothing else calls the patient while the thread runs, so no lock is needed and an SM1
// acknowledgement never waits behind a physics step longer than one step. The thread runs SCHED_FIFO
// when the system allows it, as a device's firmware answers whatever the host machine is doing. start(),
// stop() and the accessors are for one other thread (the command's main thread). No Qt.

#include "devices/exo_board/exoboard_board.h"
#include "devices/sciencemode1/sm1_device.h"
#include "devices/serial/pseudo_terminal.h"
#include "devices/sim/virtual_patient.h"
#include "engine/common/result.h"

#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace reachstim::emulator {

// The contract of `--links DIR`: one file per device holding the path of its pseudo-terminal.
inline constexpr const char* kStimulatorLink = "rehastim1";
inline constexpr const char* kExoBoardLink = "exoboard";

struct EmulatorCounters {
  long long sm1_commands = 0;
  long long sm1_refused = 0;
  long long board_samples = 0;
  long long board_host_timeouts = 0;
  long long physics_steps = 0;
  long long steps_dropped = 0;    // physics time skipped after a stall of the world thread (> 0.2 s)
  long long longest_pass_us = 0;  // the longest pass of the loop after its wait (serve, physics, board)
  long long latest_wake_us = 0;   // the latest the wait returned after its deadline
};

class PatientEmulator {
 public:
  // Builds the patient and opens both pseudo-terminals (raw). Any thread; allocates.
  static Result<std::unique_ptr<PatientEmulator>> create(const sim::SubjectParams& subject);
  ~PatientEmulator();  // stops the thread and closes the terminals
  PatientEmulator(const PatientEmulator&) = delete;
  PatientEmulator& operator=(const PatientEmulator&) = delete;

  // The slave device paths a host opens ("/dev/pts/N").
  const std::string& stimulatorPath() const { return stimulator_.path(); }
  const std::string& exoBoardPath() const { return board_.path(); }
  // Writes DIR/rehastim1 and DIR/exoboard (one line, the path; each written whole, then renamed into
  // place, so a reader never sees half a path), creating DIR if needed.
  Result<bool> writeLinks(const std::filesystem::path& dir) const;

  // Starts the world thread (the board powers up: brakes locked, Hello sent); stop() joins it.
  // The world thread asks for SCHED_FIFO (priority 70); start() returns once it knows whether it got it.
  void start();
  void stop();
  EmulatorCounters counters() const;
  bool realtimeGranted() const {
    std::lock_guard lock(mutex_);
    return realtime_;
  }

 private:
  explicit PatientEmulator(std::unique_ptr<sim::VirtualPatient> patient);
  void run();
  void serveStimulator();
  void serveBoard(std::uint64_t now_us);
  std::uint64_t now_us() const;

  std::unique_ptr<sim::VirtualPatient> patient_;  // world thread only while it runs
  serial::PseudoTerminal stimulator_;  // the slave stays open so the line exists while no host has it
  serial::PseudoTerminal board_;
  sciencemode1::Sm1Device device_;  // world thread
  exoboard::ExoskeletonBoardHardware hardware_;
  exoboard::BoardLogic board_logic_;   // world thread
  std::uint64_t lastHostByte_us_ = 0;  // world thread: the board's line last heard from the host

  std::atomic<bool> running_{false};
  std::thread thread_;
  std::int64_t epoch_ns_ = 0;
  mutable std::mutex mutex_;  // guards the members below
  std::condition_variable startedCondition_;
  bool started_ = false;
  bool realtime_ = false;
  EmulatorCounters counters_;
};

}  // namespace reachstim::emulator
