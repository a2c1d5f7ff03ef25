#include "app/cli/hardware_trial.h"

#include "app/backends/backend_factory.h"
#include "app/backends/device_state.h"
#include "app/cli/cli_output.h"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <cstdio>
#include <optional>

namespace reachstim::cli {

namespace {

// Which device the supervisor's fault points at: the acknowledgements are the stimulator's; stale or
// implausible angles are the exoskeleton's; anything else (an emergency stop, a charge) neither.
std::optional<backends::Device> deviceOfFault(const std::string& reason) {
  if (reason.rfind("stimulator", 0) == 0) {
    return backends::Device::Stimulator;
  }
  if (reason.rfind("sensor", 0) == 0 || reason.find(" angle ") != std::string::npos) {
    return backends::Device::Exoskeleton;
  }
  return std::nullopt;
}

std::string lastFault(const trials::TrialRecord& record) {
  for (auto it = record.events.rbegin(); it != record.events.rend(); ++it) {
    if (it->kind == EventKind::SafetyFault) {
      return it->detail.data();
    }
  }
  return {};
}

// One line: the device (a lost one first, else the one the fault points at) and what happened.
std::string safeStateLine(const bedside::Backends& devices, const trials::TrialRecord& record) {
  const std::string reason = lastFault(record);
  const double at_s = record.samples.empty() ? 0.0 : record.samples.back().time_s;
  const std::optional<backends::Device> blamed = deviceOfFault(reason);
  std::vector<backends::Device> order{backends::Device::Stimulator, backends::Device::Exoskeleton};
  if (blamed == backends::Device::Exoskeleton) {
    std::reverse(order.begin(), order.end());
  }
  std::string device;
  for (const backends::Device d : order) {
    const backends::DeviceState state = backends::deviceState(devices, d);
    if (state.lost || (device.empty() && blamed == d)) {
      device = (d == backends::Device::Stimulator ? "stimulator " : "exoskeleton ") + state.description;
      if (state.lost) {
        break;
      }
    }
  }
  char when[64];
  std::snprintf(when, sizeof when, "%.2f", at_s);
  std::string line = device.empty() ? std::string() : device + "; ";
  line += std::string("trial stopped in the safe state at ") + when + " s";
  if (!reason.empty()) {
    line += " (" + reason + ")";
  }
  return line;
}

// The devices' I/O threads (each backend's QThread) inherit the scheduling of the thread that starts them
// (pthread's default, and QThread's InheritPriority). Opened while this is alive, they run SCHED_FIFO 70,
// below the tick (80): the tick waits up to 20 ms for an SM1 acknowledgement that only the I/O thread can
// read, and on a loaded machine a thread at the default scheduling misses that budget. Without the
// permission they keep the default, with a warning.
class RealtimeDeviceThreads {
 public:
  RealtimeDeviceThreads() {
    pthread_getschedparam(pthread_self(), &policy_, &param_);
    sched_param realtime{};
    realtime.sched_priority = 70;
    granted_ = pthread_setschedparam(pthread_self(), SCHED_FIFO, &realtime) == 0;
    if (!granted_) {
      std::fprintf(stderr,
                   "warning: the device threads run without real-time scheduling (SCHED_FIFO not "
                   "permitted); on a loaded machine acknowledgements may come late\n");
    }
  }
  ~RealtimeDeviceThreads() {
    if (granted_) {
      pthread_setschedparam(pthread_self(), policy_, &param_);
    }
  }
  RealtimeDeviceThreads(const RealtimeDeviceThreads&) = delete;
  RealtimeDeviceThreads& operator=(const RealtimeDeviceThreads&) = delete;

 private:
  int policy_ = SCHED_OTHER;
  sched_param param_{};
  bool granted_ = false;
};

}  // namespace

std::vector<std::string> missingObjects(const tasks::TaskDefinition& task,
                                        const std::map<std::string, Eigen::Vector3d>& objects) {
  std::vector<std::string> missing;
  for (const auto& step : task.steps) {
    if (step.kind == tasks::StepKind::Move && step.target.kind == tasks::TargetKind::Object &&
        !objects.contains(step.target.name) &&
        std::find(missing.begin(), missing.end(), step.target.name) == missing.end()) {
      missing.push_back(step.target.name);
    }
  }
  return missing;
}

int runHardwareTrial(const HardwareTrialRequest& request, const tasks::TaskDefinition& task,
                     const TrialRunOptions& options) {
  backends::BackendOptions backendOptions;
  backendOptions.backend = "hardware";
  backendOptions.stimulator = request.stimulator;
  backendOptions.exoskeleton = request.exoskeleton;
  backendOptions.tracker = request.tracker;
  auto devices = [&] {
    RealtimeDeviceThreads realtime;
    return backends::makeBackends(backendOptions);
  }();
  if (!devices) {
    std::fprintf(stderr, "reachstim-cli trial: %s\n", devices.error().c_str());
    return 1;
  }
  std::fprintf(stderr, "%s: %s\n", request.subject.c_str(), devices->description.c_str());
  TrialRunOptions trialOptions = options;
  trialOptions.realtime = true;
  auto run = runTrials(*devices, request.subject, *options.calibration, task, trialOptions);
  if (!run) {
    std::fprintf(stderr, "reachstim-cli trial: %s\n", run.error().c_str());
    return 1;
  }
  auto summary = writeTrialDirectory(request.out, *run, options.link);
  if (!summary) {
    return fail("trial", summary.error());
  }
  if (!run->trials.empty() && run->trials.back().outcome == trials::TrialOutcome::EmergencyStop) {
    std::fprintf(stderr, "reachstim-cli trial: %s\n", safeStateLine(*devices, run->trials.back()).c_str());
    return 1;
  }
  return printJson(*summary);
}

}  // namespace reachstim::cli
