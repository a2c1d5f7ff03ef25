#pragma once
// A device a spec opened joins a bundle (stimulator_spec, exoskeleton_spec, tracker_spec): the bundle's
// owner keeps it alive from then on, and it is destroyed before the devices the bundle already had, so a
// stimulator sends Stop, the board host locks the brakes and a camera's thread stops while what they
// serve still exists. Any thread but the tick's; allocates.

#include "app/bedside/backends.h"

#include <memory>
#include <utility>

namespace reachstim::backends {

// `device` is a std::unique_ptr or std::shared_ptr; returns the device, now owned by `bundle.owner`.
template <class Holder>
auto adoptDevice(bedside::Backends& bundle, Holder device) -> decltype(device.get()) {
  struct Owners {
    std::shared_ptr<void> rest;  // destroyed last
    Holder device;               // destroyed first
  };
  auto* raw = device.get();
  bundle.owner = std::make_shared<Owners>(Owners{std::move(bundle.owner), std::move(device)});
  return raw;
}

}  // namespace reachstim::backends
