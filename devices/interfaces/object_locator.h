#pragma once
// Where the camera sees the task's objects (cup, alarm button, ...) before a trial, in the camera's own
// frame (paper 2.1: the Kinect locates the objects on the table). The virtual patient's camera sees the
// simulated table with its noise.

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace reachstim {

class ObjectLocator {
 public:
  virtual ~ObjectLocator() = default;
  ObjectLocator() = default;
  ObjectLocator(const ObjectLocator&) = delete;
  ObjectLocator& operator=(const ObjectLocator&) = delete;

  // Outside the tick; allocates. Each object's marker in the camera frame (m), in the order asked, NaN
  // for an object the camera does not know. `seed` fixes where the objects were put down and the camera's
  // noise, so the same seed gives the same scene.
  virtual std::vector<Eigen::Vector3d> locateObjects(const std::vector<std::string>& names,
                                                     std::uint64_t seed) const = 0;
};

}  // namespace reachstim
