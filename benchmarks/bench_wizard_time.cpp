// How long the calibration wizard takes on the virtual patient when a therapist clicks at a human pace,
// in the mode a clinic sees: the 25 Hz RealtimeRunner (wall-clock time), the therapist's hands simulated.
// The pace: 3 s to read each page, 1.5 s from "the button can be pressed" to pressing it, 0.7 s from
// seeing the motion or hearing "enough" to pressing "Motion visible" / "Maximum tolerated".
// Paper (Klauer et al. 2014, section 3): calibration alone about 2 min, with donning under 10 min.
//
//   bench_wizard_time [--fast] [--no-pace] [--subject S1..S5]
// --fast runs on the virtual clock at 20x (a quick check of the script, not the figure).
#include "app/gui/bedside_controller.h"
#include "app/gui/setup_controller.h"
#include "app/gui/setup_wizard.h"
#include "tests/support/simulated_bedside.h"
#include "tools/scripted_therapist/scripted_therapist.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>

#include <cstdio>
#include <cstring>

using namespace reachstim;

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  QApplication app(argc, argv);
  gui::BedsideOptions options;
  tools::TherapistPace pace{3.0, 1.5, 0.7};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--fast")) {
      options.mode = settings::RunMode::Fast;
      options.fast_factor = 20.0;
    } else if (!std::strcmp(argv[i], "--no-pace")) {
      pace = {};
    } else if (!std::strcmp(argv[i], "--subject") && i + 1 < argc) {
      options.subject = argv[++i];
    }
  }
  gui::BedsideController controller(support::simulatedFor(options), options);
  if (!controller.ok()) {
    std::fprintf(stderr, "%s\n", qPrintable(controller.error()));
    return 1;
  }
  gui::SetupController session(controller);
  QTemporaryDir out;
  gui::SetupWizard wizard(session, out.path());
  wizard.resize(1000, 760);
  wizard.show();

  QElapsedTimer wall;
  wall.start();
  double thresholdsDone = 0, posesDone = 0, shoulderDone = 0;
  tools::ScriptedTherapist therapist(wizard, pace, [&](const char* moment) {
    const double t = wall.elapsed() / 1000.0;
    if (!std::strcmp(moment, "thresholds_done")) {
      thresholdsDone = t;
    } else if (!std::strcmp(moment, "poses_fit")) {
      posesDone = t;
    } else if (!std::strcmp(moment, "shoulder_identified")) {
      shoulderDone = t;
    }
  });
  const auto done = therapist.runSetup();
  const double total = wall.elapsed() / 1000.0;
  if (!done) {
    std::fprintf(stderr, "the set-up did not complete: %s\n", done.error().c_str());
    return 1;
  }
  const auto& r = session.result();
  std::printf("subject %s, %s, pace: read %.1f s, click %.1f s, react %.1f s\n", qPrintable(options.subject),
              controller.realTime() ? "real time (25 Hz RealtimeRunner)" : "fast mode (20x, virtual clock)",
              pace.read_page_s, pace.click_s, pace.react_s);
  if (!controller.runnerWarning().isEmpty()) {
    std::printf("runner: %s\n", qPrintable(controller.runnerWarning()));
  }
  std::printf("wizard completed in %.1f s wall clock (%d clicks); bedside time %.1f s\n", total,
              therapist.clicks(), r.duration_s);
  std::printf("  thresholds done at %.1f s, 12 poses fitted at %.1f s, shoulder identified at %.1f s\n",
              thresholdsDone, posesDone, shoulderDone);
  std::printf("  calibration RMS %.2f cm, shoulder fit %.1f %% (delay %d), medial deltoid %.1f-%.1f uC\n",
              r.kinematics.rms_m * 100, r.shoulder.fit.fit_percent, r.shoulder.fit.model.delay,
              muscle(r.stimulation, Muscle::DeltoidMedial).threshold_uC,
              muscle(r.stimulation, Muscle::DeltoidMedial).max_uC);
  return 0;
}
