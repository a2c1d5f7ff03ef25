#pragma once
// The exoskeleton/arm MJCF (resources/models/exo_arm.xml), compiled into the library at configure
// time so the virtual patient needs no file path at run time.

#include <string_view>

namespace reachstim::sim {

// The MJCF text. Any thread; real-time safe.
std::string_view exoArmMjcf();

}  // namespace reachstim::sim
