#pragma once
// Online I-DT fixation detection (Salvucci & Goldberg 2000; REALTIME_GAZE_TRACKING.md section 2.1) with
// the two user-set thresholds of the MUNDUS eye-tracker GUI (Klauer et al. 2014, section 2.1): a spatial
// one (the dispersion every sample of the fixation must keep) and a temporal one (the dwell).
//
// The window grows while its dispersion D = (max x - min x) + (max y - min y) stays within the threshold.
// A sample that would push D beyond it restarts the window at that sample (MUNDUS: every sample has to fit
// around the cluster). Once the window has lasted the dwell time, add() reports the fixation at the
// window's centroid exactly once; further samples of the same fixation are absorbed silently until the
// window restarts, so a held gaze never selects twice.
//
// Invalid samples (blinks, lost tracking, gaze off the screen) never start, extend or report a fixation.
// A gap of invalid samples up to max_gap_s is bridged (a normal blink does not break a fixation, and the
// dwell keeps running through it); a longer gap restarts, so closed eyes or a look away never select.
// Time running backwards also restarts.
//
// Units are the caller's: screen pixels or normalised screen coordinates, seconds.
// Threading: one owner thread (the GUI or the gaze receiver). No allocation; real-time safe.

#include <optional>

namespace reachstim::gaze {

struct GazeSample {
  double time_s = 0.0;
  double x = 0.0;
  double y = 0.0;
  bool valid = false;  // false for blinks and lost tracking; x and y are then ignored
};

struct FixationSettings {
  double dispersion = 0.06;  // max (x range + y range) of one fixation, caller's units
  double dwell_s = 1.0;      // how long a fixation must last before it is reported
  double max_gap_s = 0.2;    // longest run of invalid samples bridged inside a fixation
};

struct Fixation {
  double x = 0.0;  // centroid of the window's valid samples
  double y = 0.0;
  double start_s = 0.0;     // time of the window's first sample
  double duration_s = 0.0;  // last valid sample minus first
};

class FixationDetector {
 public:
  // Owner thread.
  explicit FixationDetector(const FixationSettings& settings = {});

  // Owner thread; real-time safe. New thresholds take effect with a fresh window.
  void setSettings(const FixationSettings& settings);
  // Owner thread; real-time safe.
  const FixationSettings& settings() const { return settings_; }

  // Owner thread; real-time safe. Feeds one sample; returns the fixation on the sample that completes
  // its dwell, nothing on every other sample.
  std::optional<Fixation> add(const GazeSample& sample);

  // Owner thread; real-time safe. The window being grown (for dwell feedback), or nothing when there is
  // none (no valid sample yet, or the gap grew too long).
  std::optional<Fixation> candidate() const;

  // Owner thread; real-time safe. True once the current window was reported.
  bool reported() const { return reported_; }

  // Owner thread; real-time safe. Forgets the window: the next valid sample starts a new one (e.g. when
  // the screen changes and what was looked at is gone).
  void reset();

 private:
  void restartAt(const GazeSample& sample);
  double dispersionWith(double x, double y) const;

  FixationSettings settings_;
  bool active_ = false;
  bool reported_ = false;
  double start_s_ = 0.0;
  double last_valid_s_ = 0.0;
  double last_time_s_ = 0.0;
  bool any_time_ = false;
  double min_x_ = 0.0, max_x_ = 0.0, min_y_ = 0.0, max_y_ = 0.0;
  double sum_x_ = 0.0, sum_y_ = 0.0;
  long count_ = 0;
};

}  // namespace reachstim::gaze
