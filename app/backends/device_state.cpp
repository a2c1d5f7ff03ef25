#include "app/backends/device_state.h"

#include "devices/exo_board/exoboard_host.h"
#include "devices/sciencemode1/rehastim1_stimulator.h"

namespace reachstim::backends {

DeviceState deviceState(const bedside::Backends& backends, Device device) {
  DeviceState state;
  state.description = backends.description;
  if (device == Device::Stimulator) {
    if (const auto* rehastim = dynamic_cast<const sciencemode1::Rehastim1Stimulator*>(backends.stimulator)) {
      state.description = rehastim->description();
      state.lost = !rehastim->connected();
    } else if (backends.stimulator) {
      state.description = backends.stimulator->description();
    }
  } else if (const auto* board = dynamic_cast<const exoboard::ExoBoardHost*>(backends.exoskeleton)) {
    state.description = board->description();
    state.lost = !board->connected();
  }
  return state;
}

}  // namespace reachstim::backends
