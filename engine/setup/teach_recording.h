#pragma once
// One taught pose (teach-in of rest and mouth): the encoder angles averaged over one second with every brake
// locked and the hands off, which is also the holding check (holding_check.h): a pose whose locked joint
// slides is not taught. The wizard's teach-in (TeachActivity) and the headless set-up both record with it.
//
// States: Idle -> Recording -> Taught | Slid. start() and step() are tick-thread, real-time safe.

#include "engine/common/tick_io.h"
#include "engine/setup/holding_check.h"
#include "engine/setup/pose_averager.h"

#include <Eigen/Core>

namespace reachstim::setup {

class TeachRecording {
 public:
  enum class State { Idle, Recording, Taught, Slid };

  // The hands have just let go of the placed arm.
  void start();
  // One tick with every brake locked; returns the state after it.
  State step(const SensorFrame& frame);

  State state() const { return state_; }
  // Taught: the averaged angles (theta_u, phi_u, theta_f).
  Eigen::Vector3d meanAngles() const { return averager_.meanAngles(); }
  // Slid: which joint slid how far (rad) through its locked brake.
  Joint slidJoint() const { return holding_.slidJoint(); }
  double slid_rad() const { return holding_.slid_rad(); }

 private:
  PoseAverager averager_;
  HoldingCheck holding_;
  State state_ = State::Idle;
};

}  // namespace reachstim::setup
