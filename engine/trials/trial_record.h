#pragma once
// What one trial leaves behind: the 25 Hz samples, the events, and one result per movement command
// (the rows of the paper's Tables 2-4). Plain data, filled outside the tick from the telemetry queues.

#include "engine/common/telemetry.h"
#include "engine/motion/movement_command.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace reachstim::trials {

struct MovementResult {
  std::string name;       // from the task definition ("object", "mouth", ...)
  double start_s = 0.0;   // first tick of the movement (trial time)
  double end_s = 0.0;     // tick at which the reached position was taken
  double active_s = 0.0;  // time any joint controller was active (brake released), as Table 4 counts
  Eigen::Vector3d target_g{0, 0, 0};   // commanded hand position, global frame
  Eigen::Vector3d exo_g{0, 0, 0};      // encoder angles at end_s through the calibrated kinematics
  Eigen::Vector3d tracker_g{0, 0, 0};  // tracker at end_s through the calibrated transform
  bool tracker_valid = false;
  int slips = 0;        // brake-slip episodes detected during the movement
  int corrections = 0;  // slip corrections made (0 with --no-slip-correction)
  motion::MovementOutcome outcome = motion::MovementOutcome::Reached;
};

enum class TrialOutcome { Completed, Aborted, EmergencyStop, Interrupted };

struct TrialRecord {
  std::string subject;
  int trial = 1;
  std::string task;
  std::vector<TelemetryRecord> samples;  // time_s is trial time
  std::vector<Event> events;
  std::vector<MovementResult> movements;
  TrialOutcome outcome = TrialOutcome::Completed;
};

// File and report names of the enums. Named name(), never toString(): QTest finds a free toString() by
// ADL for its failure messages and would delete[] the literal. Any thread; real-time safe.
inline const char* name(TrialOutcome outcome) {
  switch (outcome) {
    case TrialOutcome::Completed:
      return "completed";
    case TrialOutcome::Aborted:
      return "aborted";
    case TrialOutcome::EmergencyStop:
      return "emergency_stop";
    case TrialOutcome::Interrupted:
      return "interrupted";
  }
  return "unknown";
}

inline const char* name(motion::MovementOutcome outcome) {
  switch (outcome) {
    case motion::MovementOutcome::Reached:
      return "reached";
    case motion::MovementOutcome::Saturated:
      return "saturated";
    case motion::MovementOutcome::TimedOut:
      return "timed_out";
    case motion::MovementOutcome::OffTarget:
      return "off_target";
    case motion::MovementOutcome::Unreachable:
      return "unreachable";
    case motion::MovementOutcome::Aborted:
      return "aborted";
  }
  return "unknown";
}

}  // namespace reachstim::trials
