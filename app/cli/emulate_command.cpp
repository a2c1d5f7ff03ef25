// reachstim-cli emulate --subject S1 [--seed N] --links DIR
// The virtual patient on the wall clock behind a RehaStim 1 (ScienceMode 1) and the exoskeleton board,
// each on a pseudo-terminal whose path goes into DIR/rehastim1 and DIR/exoboard (app/emulator). Serves
// until SIGINT or SIGTERM, then closes the terminals and exits 0; the link files stay.
#include "app/cli/cli_output.h"
#include "app/cli/command_options.h"
#include "app/emulator/patient_emulator.h"
#include "devices/sim/subject.h"

#include <QCoreApplication>

#include <pthread.h>
#include <signal.h>

#include <cmath>
#include <cstdio>

namespace reachstim::cli {

int runEmulateCommand(CommandOptions& args) {
  const QString& command = args.command();
  args.addOption("subject", "S1..S5", QCoreApplication::translate("Cli", "the virtual patient (default S1)"));
  args.addOption("seed", "N",
                 QCoreApplication::translate(
                     "Cli", "seed of the virtual patient, a non-negative whole number (default 1)"));
  args.addOption("links", "DIR",
                 QCoreApplication::translate(
                     "Cli", "folder for the files rehastim1 and exoboard, each holding its device's path"));
  if (auto exit = args.parse()) {
    return *exit;
  }
  auto links = args.required("links");
  auto seed = args.number("seed", 1);
  if (!links || !seed) {
    return fail(command, !links ? links.error() : seed.error());
  }
  if (*seed < 0 || *seed != std::floor(*seed)) {
    return fail(command, "--seed must be a non-negative whole number");
  }
  auto preset = sim::subjectPreset(args.value("subject", "S1").toStdString());
  if (!preset) {
    return fail(command, preset.error());
  }
  sim::SubjectParams subject = *preset;
  subject.seed = static_cast<std::uint64_t>(*seed);
  // SIGINT and SIGTERM are taken by sigwait() below; blocked before the world thread starts, so it
  // inherits the mask and the signal always reaches this thread.
  sigset_t stopSignals;
  sigemptyset(&stopSignals);
  sigaddset(&stopSignals, SIGINT);
  sigaddset(&stopSignals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stopSignals, nullptr);

  auto emulator = emulator::PatientEmulator::create(subject);
  if (!emulator) {
    std::fprintf(stderr, "reachstim-cli emulate: %s\n", emulator.error().c_str());
    return 1;
  }
  (*emulator)->start();
  if (!(*emulator)->realtimeGranted()) {
    std::fprintf(stderr,
                 "warning: the emulator runs without real-time scheduling (SCHED_FIFO not permitted); "
                 "on a loaded machine its answers may come late\n");
  }
  if (auto written = (*emulator)->writeLinks(links->toStdString()); !written) {
    return fail(command, written.error());
  }
  std::fprintf(
      stderr,
      "reachstim-cli emulate: virtual patient %s (seed %llu) ready: rehastim1 %s, exoboard %s (links "
      "in %s); SIGINT or SIGTERM ends it\n",
      subject.name.c_str(), static_cast<unsigned long long>(subject.seed),
      (*emulator)->stimulatorPath().c_str(), (*emulator)->exoBoardPath().c_str(), qPrintable(*links));
  std::fflush(stderr);
  int received = 0;
  sigwait(&stopSignals, &received);
  (*emulator)->stop();
  const emulator::EmulatorCounters c = (*emulator)->counters();
  std::fprintf(
      stderr,
      "reachstim-cli emulate: stopped by signal %d after %lld physics steps (%lld skipped); SM1 %lld "
      "commands (%lld refused); board %lld samples, %lld host timeouts; longest pass %lld us, latest "
      "wake-up %lld us\n",
      received, c.physics_steps, c.steps_dropped, c.sm1_commands, c.sm1_refused, c.board_samples,
      c.board_host_timeouts, c.longest_pass_us, c.latest_wake_us);
  return kExitOk;
}

}  // namespace reachstim::cli
