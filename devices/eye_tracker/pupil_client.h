#pragma once
// Gaze from Pupil Core over its network API (docs/REALTIME_GAZE_TRACKING.md 2.3): Pupil Remote (ZeroMQ
// REQ/REP) names the IPC backbone's SUB_PORT and tells Pupil time (`t`); a SUB socket on that port takes
// the messages of the screen's surface, whose on-surface gaze above the confidence threshold becomes
// GazePoints on the local clock.
//
// - ZeroMQ subscriptions match by prefix, so `surfaces.screen` would also deliver `surfaces.screen2`:
//   the topic frame is compared whole and anything else is skipped.
// - A message carries zero to many gaze samples; a payload that does not decode is counted in
//   malformed() and skipped, the stream goes on.
// - Clock: offset = Pupil time - local time at the midpoint of a `t` request, taken at connect and
//   every kResyncPeriod_s; the half round trip bounds its error.
// - Lost: no surface message for lost_after_s (the publisher vanished, the surface left the world
//   camera's view). ZeroMQ reconnects by itself; the first message after that is Tracking again.
//
// Threads: create() and the destructor on the owner's thread; the client's thread talks to Pupil; one
// consumer drains (GazeSource).

#include "devices/interfaces/gaze_source.h"
#include "engine/common/result.h"
#include "engine/runtime/spsc_queue.h"

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

namespace reachstim::pupil {

struct PupilOptions {
  std::string host = "127.0.0.1";
  std::uint16_t remote_port = 50020;  // Pupil Remote's default
  std::string surface = "screen";     // the Surface Tracker's name of the gaze screen
  double min_confidence = 0.6;        // below this Pupil's own docs call a datum unreliable
  double lost_after_s = 1.0;
  int request_timeout_ms = 1000;  // for each Pupil Remote request
};

class PupilClient final : public GazeSource {
 public:
  static constexpr std::size_t kQueueCapacity = 1024;  // ~8 s of 120 Hz gaze if nobody drains
  static constexpr double kResyncPeriod_s = 10.0;

  // Owner thread. Asks Pupil Remote for SUB_PORT and the time, subscribes, starts the thread. An error
  // names the endpoint and what did not answer.
  static Result<std::unique_ptr<PupilClient>> create(const PupilOptions& options);
  ~PupilClient() override;

  std::size_t drain(GazePoint* out, std::size_t max) override { return queue_.popBatch(out, max); }
  GazeSourceState state() const override { return state_.load(std::memory_order_acquire); }
  std::string describe() const override;

  // Any thread. Payloads that did not decode; messages of the right surface; the clock offset (s).
  std::uint64_t malformed() const { return malformed_.load(std::memory_order_acquire); }
  std::uint64_t messages() const { return messages_.load(std::memory_order_acquire); }
  double clockOffset() const { return offset_s_.load(std::memory_order_acquire); }
  // Any thread. Gaze the queue had no room for.
  std::uint64_t dropped() const { return queue_.dropped(); }

 private:
  struct Sockets;
  PupilClient(const PupilOptions& options, std::unique_ptr<Sockets> sockets, double offset_s);
  void run();

  const PupilOptions options_;
  std::unique_ptr<Sockets> sockets_;
  SpscQueue<GazePoint, kQueueCapacity> queue_;
  std::atomic<GazeSourceState> state_{GazeSourceState::Connecting};
  std::atomic<std::uint64_t> malformed_{0};
  std::atomic<std::uint64_t> messages_{0};
  std::atomic<double> offset_s_{0.0};
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

// Seconds on the local clock the samples carry (std::chrono::steady_clock). Any thread.
double localSeconds();

}  // namespace reachstim::pupil
