// Real-time factor of the virtual patient plus the whole engine (ArmSystem tick: task machine, mover,
// controllers, safety supervisor, telemetry) for drinking trials under the virtual clock.
//   bench_headless_trial [--subject S1] [--trials 20]
// Prints the simulated trial time, the wall time of the trials alone (set-up excluded) and their ratio.
#include "app/backends/simulated_backends.h"
#include "app/bedside/simulated_setup.h"
#include "app/bedside/headless_trial.h"
#include "app/task_files/task_library.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

using namespace reachstim;

int main(int argc, char** argv) {
  std::string subjectName = "S1";
  int trials = 20;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--subject"))
      subjectName = argv[i + 1];
    if (!std::strcmp(argv[i], "--trials"))
      trials = std::max(1, std::atoi(argv[i + 1]));
  }
  auto subject = sim::subjectPreset(subjectName);
  auto task = task_files::loadTaskResource("drinking");
  if (!subject || !task) {
    std::fprintf(stderr, "bench_headless_trial: %s\n",
                 !subject ? subject.error().c_str() : task.error().c_str());
    return 2;
  }
  auto patient = sim::VirtualPatient::create(*subject);
  if (!patient) {
    std::fprintf(stderr, "bench_headless_trial: %s\n", patient.error().c_str());
    return 1;
  }
  const auto setupStart = std::chrono::steady_clock::now();
  auto setup = bedside::runSimulatedSetup(backends::simulatedBackends(**patient));
  const double setupWall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - setupStart).count();
  if (!setup) {
    std::fprintf(stderr, "bench_headless_trial: set-up failed: %s\n", setup.error().c_str());
    return 1;
  }
  double simulated = 0.0;
  int completed = 0;
  std::array<double, 2> intensities{0, 0};
  const auto start = std::chrono::steady_clock::now();
  for (int t = 1; t <= trials; ++t) {
    bedside::HeadlessTrialOptions options;
    options.subject = subjectName;
    options.trial = t;
    options.seed = static_cast<std::uint64_t>(t);
    auto trial = bedside::runHeadlessTrial(backends::simulatedBackends(**patient), *setup, *task, options,
                                            intensities);
    if (!trial) {
      std::fprintf(stderr, "bench_headless_trial: %s\n", trial.error().c_str());
      return 1;
    }
    completed += trial->outcome == trials::TrialOutcome::Completed ? 1 : 0;
    simulated += trial->samples.empty() ? 0.0 : trial->samples.back().time_s + kSamplePeriod;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("subject %s: %d drinking trials (%d completed)\n", subjectName.c_str(), trials, completed);
  std::printf("set-up: %.1f s simulated in %.3f s wall (real-time factor %.0fx)\n", setup->duration_s,
              setupWall, setup->duration_s / setupWall);
  std::printf("trials: %.1f s simulated in %.3f s wall\n", simulated, wall);
  std::printf("real-time factor (virtual patient + engine, trials): %.0fx\n", simulated / wall);
  return 0;
}
