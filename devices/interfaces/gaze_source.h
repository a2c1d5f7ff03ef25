#pragma once
// Where the user's gaze comes from (paper 2.1: the eye-tracker screen): an eye tracker that delivers
// samples in normalised screen coordinates. The mouse pointer is the default and the fallback; it needs
// no object of this kind (the gaze screen reads the pointer itself), so a null GazeSource means "mouse".
//
// Threads: the source produces on its own thread; one consumer thread (the GUI) calls drain() and the
// queries.

#include <cstddef>
#include <string>

namespace reachstim {

struct GazePoint {
  double time_s = 0.0;  // local monotonic clock (std::chrono::steady_clock), s
  double x = 0.0;       // normalised screen coordinates: 0..1, origin top left, y down
  double y = 0.0;
  bool valid = false;  // false: the eye was not on the screen or the tracker was not sure
};

enum class GazeSourceState {
  Connecting,  // no sample yet
  Tracking,    // samples arrive
  Lost,        // none for longer than the source allows: the tracker (or its publisher) is gone
};

class GazeSource {
 public:
  virtual ~GazeSource() = default;
  GazeSource() = default;
  GazeSource(const GazeSource&) = delete;
  GazeSource& operator=(const GazeSource&) = delete;

  // Consumer thread; real-time safe. Moves up to `max` waiting samples into `out`, oldest first.
  virtual std::size_t drain(GazePoint* out, std::size_t max) = 0;
  // Any thread; real-time safe.
  virtual GazeSourceState state() const = 0;
  // Consumer thread; allocates. What the status line shows ("Pupil Core tcp://127.0.0.1:50020 screen").
  virtual std::string describe() const = 0;
};

}  // namespace reachstim
