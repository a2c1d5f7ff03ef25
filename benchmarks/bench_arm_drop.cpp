// The largest drop after a stop (docs/SAFETY.md "The arm never falls"): for each subject, the whole
// headless set-up and one drinking trial are run again and again, each time stopped (zero charge, every
// brake locked in the same tick) at another moment, and the largest movement of any joint within the 2 s
// after the stop is printed per phase. No brake is failed here, so every joint counts.
//   bench_arm_drop [--subjects S1,S2,S3,S4,S5] [--step 0.5] [--min-per-phase 6] [--phases poses,step]
// --step: seconds between stop moments within a phase; every phase gets at least --min-per-phase moments.
// --phases: only the phases whose name contains one of these words (all phases without it).
//   bench_arm_drop --trace S5@290.76 [--trace-before 3]
// --trace: one stop only (subject@seconds on the patient clock, as the table's "worst stop"), printed tick by
// tick as CSV from --trace-before seconds before it to 2 s after: why that joint slid.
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

// The ticks around one stop as CSV on stdout.
int printTrace(const std::string& spec, double before_s, const tasks::TaskDefinition& task) {
  const auto at = spec.find('@');
  const double stop_s = at == std::string::npos ? 0.0 : std::atof(spec.c_str() + at + 1);
  if (at == std::string::npos || !(stop_s > 0.0) || !(before_s >= 0.0)) {
    std::fprintf(stderr,
                 "bench_arm_drop: --trace wants SUBJECT@SECONDS (e.g. S5@290.76), --trace-before >= 0\n");
    return 2;
  }
  auto outcome = armdrop::stopAt(spec.substr(0, at), task, stop_s, std::max(before_s, 1e-3));
  if (!outcome) {
    std::fprintf(stderr, "bench_arm_drop: %s\n", outcome.error().c_str());
    return 1;
  }
  std::printf(
      "t_s,since_stop_s,theta_u_deg,phi_u_deg,theta_f_deg,theta_f_dot_deg_s,biceps_uC,biceps_Nm,"
      "elbow_brake_Nm,elbow_brake_fraction,elbow_stuck\n");
  for (const armdrop::TraceRow& r : outcome->trace) {
    std::printf("%.2f,%.2f,%.2f,%.2f,%.2f,%.1f,%.3f,%.3f,%.3f,%.2f,%d\n", r.t_s, r.t_s - outcome->stop_s,
                r.angle_rad[0] / kDeg, r.angle_rad[1] / kDeg, r.angle_rad[2] / kDeg,
                r.velocity_rad_s[2] / kDeg, r.biceps_uC, r.biceps_torque_Nm, r.elbow_brake_Nm,
                r.elbow_brake_fraction, r.elbow_stuck ? 1 : 0);
  }
  std::printf("# stop at %.2f s (%s); moved in 2 s: theta_u %.2f, phi_u %.2f, theta_f %.2f deg\n",
              outcome->stop_s, outcome->ended.c_str(), outcome->moved_rad[0] / kDeg,
              outcome->moved_rad[1] / kDeg, outcome->moved_rad[2] / kDeg);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> subjects{"S1", "S2", "S3", "S4", "S5"};
  double step_s = 0.5;
  int minPerPhase = 6;
  std::vector<std::string> phaseWords;
  std::string trace;
  double traceBefore_s = 3.0;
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
    } else if (!std::strcmp(argv[i], "--trace") && hasValue) {
      trace = argv[++i];
    } else if (!std::strcmp(argv[i], "--trace-before") && hasValue) {
      traceBefore_s = std::atof(argv[++i]);
    } else {
      std::fprintf(
          stderr,
          "usage: bench_arm_drop [--subjects S1,...] [--step S] [--min-per-phase N] [--phases W,...]\n"
          "       bench_arm_drop --trace SUBJECT@SECONDS [--trace-before S]\n");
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
  if (!trace.empty()) {
    return printTrace(trace, traceBefore_s, *task);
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
