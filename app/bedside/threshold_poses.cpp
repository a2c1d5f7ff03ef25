#include "app/bedside/threshold_poses.h"

#include <cmath>

namespace reachstim::bedside {

namespace {
constexpr double kDeg = M_PI / 180.0;
}  // namespace

JointArray thresholdPose(Muscle m) {
  switch (m) {
    case Muscle::DeltoidMedial:
      return {10 * kDeg, 0.0, 30 * kDeg};
    case Muscle::DeltoidAnterior:
      return {45 * kDeg, 10 * kDeg, 60 * kDeg};
    case Muscle::DeltoidPosterior:
      return {45 * kDeg, 20 * kDeg, 60 * kDeg};
    case Muscle::Biceps:
      return {30 * kDeg, 0.0, 20 * kDeg};
  }
  return {};
}

double motionDirection(Muscle m) {
  return m == Muscle::DeltoidPosterior ? -1.0 : 1.0;  // paper Table 1
}

}  // namespace reachstim::bedside
