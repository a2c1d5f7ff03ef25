#pragma once
// A picture of the arm and its target, seen from above and from the side, so that one glance tells the
// therapist where the hand is. Drawn with QPainter from the calibrated geometry and the joint angles
// through the engine's forward kinematics (global frame: origin in the shoulder, x forward, y left,
// z up). Shows a model only; it decides nothing.
//
// Threading: GUI thread only, every method.

#include "engine/common/arm.h"
#include "engine/kinematics/arm_geometry.h"

#include <Eigen/Core>

#include <QWidget>

#include <optional>

namespace reachstim {

class ArmView : public QWidget {
  Q_OBJECT
 public:
  // GUI thread.
  explicit ArmView(QWidget* parent = nullptr);

  // GUI thread. The calibrated lengths and forearm rotation (engine/kinematics/arm_geometry.h).
  void setArmGeometry(const ArmGeometry& geometry);
  // GUI thread. Measured joint angles (theta_u, phi_u, theta_f), rad; non-finite angles show "no pose".
  void setAngles(const JointArray& angles_rad);
  // GUI thread. Where the hand should go, global frame, m.
  void setTarget(const Eigen::Vector3d& target_g);
  // GUI thread.
  void clearTarget();
  // GUI thread. The target shown, if any.
  const std::optional<Eigen::Vector3d>& target() const { return target_; }

  // GUI thread.
  QSize sizeHint() const override { return {520, 280}; }
  QSize minimumSizeHint() const override { return {160, 90}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  ArmGeometry geometry_;
  JointArray angles_{};
  std::optional<Eigen::Vector3d> target_;
};

}  // namespace reachstim
