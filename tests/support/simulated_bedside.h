#pragma once
// The virtual patient's devices for GUI tests and tools, made by the same factory the application uses
// (app/backends) from the subject and seed of the GUI's options. Aborts the test on failure (a preset that
// does not exist is a bug in the test).

#include "app/backends/backend_factory.h"
#include "app/gui/bedside_controller.h"

#include <QtGlobal>

namespace reachstim::support {

inline bedside::Backends simulatedFor(const gui::BedsideOptions& options) {
  backends::BackendOptions devices;
  devices.subject = options.subject.toStdString();
  devices.seed = options.seed;
  auto made = backends::makeBackends(devices);
  if (!made) {
    qFatal("virtual patient: %s", made.error().c_str());
  }
  return std::move(made.value());
}

}  // namespace reachstim::support
