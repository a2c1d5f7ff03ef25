// reachstim-cli stim --device SPEC --channel N --charge Q --seconds S [--ack-timeout-ms MS]
// A bench check of one electrode pair on a real stimulator, with the application's limits: the device in
// channel list mode at 25 Hz (its backend), only channel N stimulated, the charge ramped from zero at the
// set-up's threshold ramp rate (setup::ThresholdConfig, 1 uC/s) up to Q and held there until S seconds
// have passed, then a zero update and a Stop. Q may not exceed the set-up's search limit (40 uC, the most
// ReachStim ever gives an uncalibrated muscle) nor the device's 63.5 uC; the backend splits each charge
// into pulse width and current by paper 2.3.
//
// Every acknowledgement is counted; a missing or negative one ends stimulation in that tick (zero update,
// Stop) and the command exits 1 with one line saying what happened. SIGINT and SIGTERM do the same: the
// main thread waits for them (sigtimedwait, not a handler) and raises an EmergencyStop whose reaction is
// the stimulator's stopAll(), so the Stop leaves at once; the tick then ends the run.
//
// Threads: the 25 Hz tick (RealtimeRunner) sends the updates; the main thread waits for signals and the
// end, then reads the counts.
#include "app/backends/stimulator_spec.h"
#include "app/bedside/stop_reactions.h"
#include "app/cli/cli_output.h"
#include "app/cli/command_options.h"
#include "engine/common/c_format.h"
#include "engine/runtime/realtime_runner.h"
#include "engine/safety/supervisor.h"
#include "engine/setup/threshold_procedure.h"

#include <QCoreApplication>

#include <signal.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

namespace reachstim::cli {

namespace {

constexpr int kExitStimFailed = 1;
constexpr double kMaxSeconds = 600.0;
// The Stop at the end: how long its acknowledgement may take to be counted.
constexpr auto kFinalStopWait = std::chrono::seconds(2);

enum class Ending { None, Completed, Nack, Missing, Interrupted };

const char* outcomeName(Ending e) {
  switch (e) {
    case Ending::Completed:
      return "completed";
    case Ending::Nack:
      return "negative acknowledgement";
    case Ending::Missing:
      return "missing acknowledgement";
    case Ending::Interrupted:
      return "interrupted";
    case Ending::None:
      break;
  }
  return "running";
}

struct StimPlan {
  Muscle muscle = Muscle::Biceps;
  double charge_uC = 0.0;
  double seconds = 0.0;
  double ramp_uC_per_s = setup::ThresholdConfig{}.ramp_uC_per_s;
};

// The 25 Hz tick of the bench run. Real-time safe: no allocation (acknowledgements() reads atomics).
class StimTick final : public TickHandler {
 public:
  StimTick(Stimulator& stimulator, const EmergencyStop& stop, const StimPlan& plan)
      : stimulator_(stimulator), stop_(stop), plan_(plan) {}

  void tick(const TickContext& context) noexcept override {
    if (ending_.load(std::memory_order_acquire) != Ending::None) {
      return;
    }
    if (stop_.raised()) {
      end(Ending::Interrupted, context);
      return;
    }
    if (context.scheduled_s >= plan_.seconds - 1e-9) {
      end(Ending::Completed, context);
      return;
    }
    // A tick carries the ramp's value at the end of its period (so the first update is not zero), on the
    // wall clock: a skipped period (overrun) does not slow the ramp down.
    const double q = std::min(plan_.charge_uC, plan_.ramp_uC_per_s * (context.scheduled_s + kSamplePeriod));
    MuscleArray charges{};
    charges[index(plan_.muscle)] = q;
    const auto before = stimulator_.acknowledgements();
    const bool acked = stimulator_.send(charges);
    updates_.fetch_add(1, std::memory_order_relaxed);
    peak_uC_.store(std::max(peak_uC_.load(std::memory_order_relaxed), q), std::memory_order_relaxed);
    if (!acked) {
      const auto after = stimulator_.acknowledgements();
      const bool nacked = before && after && after->nacked > before->nacked;
      failedCharge_uC_.store(q, std::memory_order_relaxed);
      end(nacked ? Ending::Nack : Ending::Missing, context);
    }
  }

  Ending ending() const { return ending_.load(std::memory_order_acquire); }
  double endedAt_s() const { return endedAt_s_.load(std::memory_order_relaxed); }
  double failedCharge_uC() const { return failedCharge_uC_.load(std::memory_order_relaxed); }
  int updates() const { return updates_.load(std::memory_order_relaxed); }
  double peak_uC() const { return peak_uC_.load(std::memory_order_relaxed); }
  // Commands sent before the final Stop (0 for a device that does not count them).
  std::uint64_t sentBeforeStop() const { return sentBeforeStop_.load(std::memory_order_relaxed); }

 private:
  // Ends stimulation in this tick: a zero update, then Stop.
  void end(Ending why, const TickContext& context) noexcept {
    stimulator_.send(MuscleArray{});
    const auto acks = stimulator_.acknowledgements();
    sentBeforeStop_.store(acks ? acks->sent : 0, std::memory_order_relaxed);
    stimulator_.stopAll();
    endedAt_s_.store(context.now_s, std::memory_order_relaxed);
    ending_.store(why, std::memory_order_release);
  }

  Stimulator& stimulator_;
  const EmergencyStop& stop_;
  const StimPlan plan_;
  std::atomic<Ending> ending_{Ending::None};
  std::atomic<double> endedAt_s_{0.0};
  std::atomic<double> failedCharge_uC_{0.0};
  std::atomic<double> peak_uC_{0.0};
  std::atomic<int> updates_{0};
  std::atomic<std::uint64_t> sentBeforeStop_{0};
};

// Blocks SIGINT and SIGTERM in this thread and in every thread it creates from now on (the device's I/O
// thread, the tick), so they arrive only through sigtimedwait() below; restores the mask when it goes.
class StopSignals {
 public:
  StopSignals() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGINT);
    sigaddset(&set_, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set_, &previous_);
  }
  ~StopSignals() {
    // Discard what is pending, so unblocking cannot kill the process after the run.
    timespec none{0, 0};
    while (sigtimedwait(&set_, nullptr, &none) > 0) {
    }
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // Waits up to `ms` for one of them; its number, or 0.
  int wait(int ms) const {
    const timespec timeout{0, static_cast<long>(ms) * 1'000'000L};
    const int got = sigtimedwait(&set_, nullptr, &timeout);
    return got > 0 ? got : 0;
  }

 private:
  sigset_t set_{};
  sigset_t previous_{};
};

bool settled(const StimulatorAcks& a) {
  return a.sent == a.acked + a.nacked + a.missing;
}

// The counts once the final Stop has been answered (or kFinalStopWait passed): true when it was.
bool waitForFinalStop(const Stimulator& stimulator, std::uint64_t sentBeforeStop) {
  const auto deadline = std::chrono::steady_clock::now() + kFinalStopWait;
  for (;;) {
    const auto acks = stimulator.acknowledgements();
    if (!acks) {
      return true;  // nothing to wait for
    }
    if (acks->sent > sentBeforeStop && settled(*acks)) {
      return true;
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

}  // namespace

int runStimCommand(CommandOptions& args) {
  const QString& command = args.command();
  args.addOption(
      "device", "SPEC",
      QCoreApplication::translate("Cli", "the stimulator: rehastim1:PORT, rehastim2:PORT or rehamove3:PORT"));
  args.addOption("channel", "N",
                 QCoreApplication::translate("Cli",
                                             "1 biceps, 2 anterior deltoid, 3 posterior deltoid, "
                                             "4 medial deltoid"));
  args.addOption("charge", "Q",
                 QCoreApplication::translate("Cli", "charge to ramp up to and hold (uC, at most 40)"));
  args.addOption("seconds", "S", QCoreApplication::translate("Cli", "length of the run, ramp included (s)"));
  args.addOption(
      "ack-timeout-ms", "MS",
      QCoreApplication::translate("Cli", "acknowledgement wait per command (default: the device's)"));
  if (auto exit = args.parse()) {
    return *exit;
  }
  auto device = args.required("device");
  if (!device) {
    return fail(command, device.error());
  }
  auto channel = args.requiredNumber("channel");
  if (!channel) {
    return fail(command, channel.error());
  }
  const auto muscle = muscleOnChannel(static_cast<int>(*channel));
  if (!muscle || *channel != std::floor(*channel)) {
    return fail(command, "--channel must be 1, 2, 3 or 4, not " + formatC("%g", *channel));
  }
  auto charge = args.requiredNumber("charge");
  if (!charge) {
    return fail(command, charge.error());
  }
  const double limit_uC = std::min(setup::ThresholdConfig{}.search_limit_uC, kDeviceMaxChargeUC);
  if (!(*charge > 0.0)) {
    return fail(command, "--charge must be a positive number of uC, not " + formatC("%g", *charge));
  }
  if (!(*charge <= limit_uC)) {
    return fail(command, formatC("--charge %g uC is above the limit of %g uC (the set-up's threshold search "
                                 "limit; the device's maximum is %g uC)",
                                 *charge, limit_uC, kDeviceMaxChargeUC));
  }
  auto seconds = args.requiredNumber("seconds");
  if (!seconds) {
    return fail(command, seconds.error());
  }
  if (!(*seconds > 0.0 && *seconds <= kMaxSeconds)) {
    return fail(command, formatC("--seconds must be in (0, %g], not %g", kMaxSeconds, *seconds));
  }
  auto ackTimeout = args.number("ack-timeout-ms", 0.0);
  if (!ackTimeout) {
    return fail(command, ackTimeout.error());
  }
  if (!(*ackTimeout >= 0.0 && *ackTimeout <= 10000.0)) {
    return fail(command, formatC("--ack-timeout-ms must be in [0, 10000], not %g", *ackTimeout));
  }

  const StopSignals stopSignals;  // before any thread starts, so none of them takes the signals
  backends::StimulatorOpenOptions open;
  open.ack_timeout_ms = static_cast<int>(*ackTimeout);
  auto opened = backends::openStimulator(device->toStdString(), open);
  if (!opened) {
    return fail(command, opened.error());
  }
  Stimulator& stimulator = **opened;
  EmergencyStop stop;
  bedside::addStopReactions(stop, stimulator, nullptr);

  StimPlan plan;
  plan.muscle = *muscle;
  plan.charge_uC = *charge;
  plan.seconds = *seconds;
  StimTick tick(stimulator, stop, plan);
  RealtimeRunner runner;
  if (auto started = runner.start(tick); !started) {
    stimulator.stopAll();
    return fail(command, "the 25 Hz loop did not start: " + started.error());
  }
  if (const std::string warning = runner.schedulingWarning(); !warning.empty()) {
    std::fprintf(stderr, "reachstim-cli stim: %s\n", warning.c_str());
  }
  const char* signalName = nullptr;
  while (tick.ending() == Ending::None) {
    if (const int sig = stopSignals.wait(10); sig != 0 && !signalName) {
      signalName = sig == SIGINT ? "SIGINT" : "SIGTERM";
      stop.raise(sig == SIGINT ? EStopSource::Keyboard : EStopSource::Software);  // Stop goes out now
    }
  }
  runner.stop();
  const bool stopAnswered = waitForFinalStop(stimulator, tick.sentBeforeStop());
  const Ending ending = tick.ending();
  const auto acks = stimulator.acknowledgements();

  QJsonObject counts;
  if (acks) {
    counts = {{"sent", static_cast<qint64>(acks->sent)},
              {"acked", static_cast<qint64>(acks->acked)},
              {"nacked", static_cast<qint64>(acks->nacked)},
              {"missing", static_cast<qint64>(acks->missing)}};
  }
  const bool everyAck = acks && settled(*acks) && acks->nacked == 0 && acks->missing == 0;
  const std::string description = stimulator.description();
  printJson({{"device", QString::fromStdString(description)},
             {"channel", static_cast<int>(*channel)},
             {"muscle", QString::fromUtf8(name(*muscle).data(), static_cast<int>(name(*muscle).size()))},
             {"charge_uC", *charge},
             {"peak_charge_uC", tick.peak_uC()},
             {"ramp_uC_per_s", plan.ramp_uC_per_s},
             {"seconds", *seconds},
             {"updates", tick.updates()},
             {"acks", counts},
             {"outcome", QString::fromUtf8(outcomeName(ending))}});

  std::string problem;
  if (ending == Ending::Interrupted) {
    problem = formatC("interrupted by %s at %.2f s; stimulation stopped", signalName ? signalName : "a stop",
                      tick.endedAt_s());
  } else if (ending == Ending::Nack || ending == Ending::Missing) {
    problem = formatC("%s at %.2f s (channel %d, %.2f uC): stimulation stopped (zero update, Stop); ",
                      ending == Ending::Nack ? "negative acknowledgement" : "no acknowledgement",
                      tick.endedAt_s(), static_cast<int>(*channel), tick.failedCharge_uC()) +
              description;
  } else if (!stopAnswered || !everyAck) {
    problem = "not every acknowledgement came (the final Stop's included): " + description;
  }
  if (!problem.empty()) {
    std::fprintf(stderr, "reachstim-cli stim: %s\n", problem.c_str());
    return kExitStimFailed;
  }
  if (tick.peak_uC() < *charge - 1e-9) {
    std::fprintf(stderr, "reachstim-cli stim: note: the ramp reached %.2f of %.2f uC in %.2f s (%.1f uC/s)\n",
                 tick.peak_uC(), *charge, *seconds, plan.ramp_uC_per_s);
  }
  return kExitOk;
}

}  // namespace reachstim::cli
