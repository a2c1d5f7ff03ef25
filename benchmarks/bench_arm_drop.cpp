// The largest drop after a stop (docs/SAFETY.md "The arm never falls"): for each subject, the whole
// headless set-up and one drinking trial are run again and again, each time stopped (zero charge, every
// brake locked in the same tick) at another moment, and the largest movement of any joint within the 2 s
// after the stop is printed per phase. No brake is failed here, so every joint counts.
//   bench_arm_drop [--subjects S1,S2,S3,S4,S5] [--step 0.5] [--min-per-phase 6] [--phases poses,step]
// --step: seconds between stop moments within a phase; every phase gets at least --min-per-phase moments.
// --phases: only the phases whose name contains one of these words (all phases without it).
#include "app/task_files/task_library.h"
#include "tools/arm_drop/arm_drop_probe.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

using namespace reachstim;

namespace {

constexpr double kDeg = M_PI / 180.0;

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) {
      out.push_back(item);
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> subjects{"S1", "S2", "S3", "S4", "S5"};
  double step_s = 0.5;
  int minPerPhase = 6;
  std::vector<std::string> phaseWords;
  for (int i = 1; i < argc; ++i) {
    const bool hasValue = i + 1 < argc;
    if (!std::strcmp(argv[i], "--subjects") && hasValue) {
      subjects = split(argv[++i]);
    } else if (!std::strcmp(argv[i], "--step") && hasValue) {
      step_s = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--min-per-phase") && hasValue) {
      minPerPhase = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--phases") && hasValue) {
      phaseWords = split(argv[++i]);
    } else {
      std::fprintf(
          stderr,
          "usage: bench_arm_drop [--subjects S1,...] [--step S] [--min-per-phase N] [--phases W,...]\n");
      return 2;
    }
  }
  if (!(step_s > 0.0) || minPerPhase < 1 || subjects.empty()) {
    std::fprintf(stderr, "bench_arm_drop: --step must be > 0, --min-per-phase >= 1, a subject given\n");
    return 2;
  }
  auto task = task_files::loadTaskResource("drinking");
  if (!task) {
    std::fprintf(stderr, "bench_arm_drop: %s\n", task.error().c_str());
    return 2;
  }

  const auto wallStart = std::chrono::steady_clock::now();
  double worstDeg = 0.0;
  std::string worstWhere;
  int runs = 0;
  std::printf("%-4s %-28s %6s %9s %9s %9s %9s  %s\n", "subj", "phase", "stops", "theta_u", "phi_u", "theta_f",
              "max[deg]", "worst stop (s)");
  for (const std::string& subject : subjects) {
    auto phases = armdrop::referencePhases(subject, *task);
    if (!phases) {
      std::fprintf(stderr, "bench_arm_drop: %s\n", phases.error().c_str());
      return 1;
    }
    for (const armdrop::PhaseSpan& phase : *phases) {
      const double length = phase.end_s - phase.start_s;
      const bool wanted =
          phaseWords.empty() || std::any_of(phaseWords.begin(), phaseWords.end(), [&](const std::string& w) {
            return phase.name.find(w) != std::string::npos;
          });
      if (length <= 0.0 || !wanted) {
        continue;
      }
      const int count = std::max(minPerPhase, static_cast<int>(length / step_s));
      JointArray moved{};
      double phaseWorst = 0.0, phaseWorstAt = phase.start_s;
      int stops = 0;
      for (int k = 0; k < count; ++k) {
        const double t = phase.start_s + (k + 0.5) * length / count;
        auto outcome = armdrop::stopAt(subject, *task, t);
        ++runs;
        if (!outcome) {
          std::fprintf(stderr, "bench_arm_drop: %s at %.2f s: %s\n", subject.c_str(), t,
                       outcome.error().c_str());
          return 1;
        }
        if (!outcome->stopped) {
          continue;
        }
        ++stops;
        for (std::size_t j = 0; j < kJointCount; ++j) {
          moved[j] = std::max(moved[j], outcome->moved_rad[j]);
          if (outcome->moved_rad[j] > phaseWorst) {
            phaseWorst = outcome->moved_rad[j];
            phaseWorstAt = outcome->stop_s;
          }
        }
      }
      std::printf("%-4s %-28s %6d %9.2f %9.2f %9.2f %9.2f  %.2f\n", subject.c_str(), phase.name.c_str(),
                  stops, moved[0] / kDeg, moved[1] / kDeg, moved[2] / kDeg, phaseWorst / kDeg, phaseWorstAt);
      if (phaseWorst / kDeg > worstDeg) {
        worstDeg = phaseWorst / kDeg;
        worstWhere = subject + ", " + phase.name;
      }
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  std::printf(
      "largest movement of any joint in the 2 s after a stop: %.2f deg (%s); %d stop runs in %.0f s\n",
      worstDeg, worstWhere.c_str(), runs, wall);
  return 0;
}
