#pragma once
// What the device status header shows of each device of a Backends bundle: what it is, its port and
// whether it is still there, with the device's own words for why not. The readings (invalid angles,
// missing acknowledgements) are what makes the supervisor stop; a report only tells the therapist which
// device it was and what happened to it.
//
// Threads: a DeviceReporter is called from any thread but the tick (the GUI polls it a few times a
// second); it may take the device's own lock for a string copy, so it is not real-time safe. It is valid
// as long as the bundle's owner keeps the devices alive.

#include <array>
#include <cstddef>
#include <functional>
#include <string>

namespace reachstim::bedside {

enum class DeviceRole : std::size_t { Stimulator, Exoskeleton, Tracker };
inline constexpr std::size_t kDeviceRoles = 3;

struct DeviceReport {
  std::string name;       // "RehaStim 1", "exoskeleton board", "virtual patient"
  std::string port;       // the serial device; "" when there is none
  bool connected = true;  // false once the device is gone (its port vanished)
  std::string detail;     // the device's own description, with why it is down when it is
};

using DeviceReporter = std::function<DeviceReport()>;
using DeviceReporters = std::array<DeviceReporter, kDeviceRoles>;  // by DeviceRole; null: no report

}  // namespace reachstim::bedside
