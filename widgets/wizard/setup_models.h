#pragma once
// What the calibration wizard's pages show: plain values the session fills from the engine procedures'
// status. The pages only display these and emit intents; every number here was computed elsewhere.

#include "engine/common/arm.h"
#include "engine/common/stimulation_calibration.h"

#include <QString>
#include <QVector>

#include <array>
#include <complex>

namespace reachstim::wizard {

// Where the therapist's (simulated) hands are: idle, moving the arm, holding it still, locking the brakes.
enum class Hands { Off, Guiding, Holding, Locking };

struct PreflightModel {
  QStringList problems;  // empty: ready to start
  QString backend;       // e.g. "virtual patient S1 (fast mode)"
};

struct ThresholdModel {
  std::array<bool, kMuscleCount> onsetFound{};
  std::array<bool, kMuscleCount> maximumFound{};
  std::array<bool, kMuscleCount> brakeLimited{};  // the maximum is where the muscle slipped its locked brake
  StimulationCalibration values{};
  int rampingMuscle = -1;  // index(Muscle) being ramped, -1 when none
  double charge_uC = 0.0;
  double searchLimit_uC = 40.0;
  double moved_deg = 0.0;           // joint motion in the muscle's direction since the ramp started
  bool patientSaysMax = false;      // the (virtual) patient reports the limit of tolerance
  bool contractionVisible = false;  // the (virtual) muscle visibly contracts under the skin
  bool atSearchLimit = false;
  bool holding = false;  // the joint moved far enough: its brake holds it while the ramp goes on
  Hands hands = Hands::Off;
  bool complete = false;  // every maximum and the medial deltoid's onset found
  bool latched = false;   // the safety supervisor stopped everything
  bool pending = false;   // a click has not reached the procedure yet
};

struct PoseRow {
  std::array<double, 3> suggested_deg{};
  enum class State { Pending, Recording, Recorded, Failed } state = State::Pending;
  std::array<double, 3> hand_g{};  // where the hand is at the suggested pose (nominal geometry), m
  bool handHeld = false;           // records held by the therapist (the brakes cannot hold it resting)
};

// Without simulated hands: the brakes released for placement by the therapist's own hands.
struct PlacementModel {
  bool released = false;
  double remaining_s = 0.0;  // until they lock again by themselves
  bool timedOut = false;     // the last release ended by the timeout
};

struct PoseModel {
  QVector<PoseRow> poses;
  int next = -1;       // first pose not yet recorded
  int recording = -1;  // pose being averaged
  Hands hands = Hands::Off;
  bool hasFit = false;
  double rms_m = 0.0;
  double rmsWarning_m = 0.02;  // above this the page warns (the paper's subjects: 0.4-1.8 cm)
  QString fitError;            // why the fit was refused (empty when it worked)
  double upperArm_m = 0.0, forearm_m = 0.0, humeralRotation_deg = 0.0;
  PlacementModel placement;
  bool latched = false;
  bool pending = false;
};

struct ShoulderModel {
  bool running = false;   // the step response is being recorded
  bool recorded = false;  // recorded (and identified, when identified is true)
  double progress = 0.0;
  double low_uC = 0.0, high_uC = 0.0;
  Hands hands = Hands::Off;
  QVector<double> time_s, measured_deg, simulated_deg;  // the recording and the model's response
  bool identified = false;
  QString error;
  double fit_percent = 0.0;
  int delay = 0;
  double b0 = 0.0, a1 = 0.0, a2 = 0.0;
  QVector<std::complex<double>> poles;  // the designed closed loop's poles (z plane)
  bool accepted = false;
  bool latched = false;
  bool pending = false;
};

struct TeachInModel {
  std::array<bool, 2> taught{};  // [rest, mouth]
  std::array<std::array<double, 3>, 2> angles_deg{};
  int teaching = -1;  // 0 rest, 1 mouth while averaging
  // Why the last teaching of that pose failed: the brakes cannot hold it (empty otherwise).
  std::array<QString, 2> cannotHold{};
  Hands hands = Hands::Off;
  PlacementModel placement;
  bool latched = false;
  bool pending = false;
};

struct SummaryModel {
  QStringList lines;   // one per step
  QString storedPath;  // calibration.json once written
  QString error;       // why it could not be written
};

}  // namespace reachstim::wizard
