#pragma once
// A scripted therapist for the virtual patient: goes through the calibration wizard by pressing its real
// buttons, as the wizard test does, at a chosen pace -- zero for demonstrations in the fast mode, human
// reaction times for the completion-time benchmark in real time. It watches what the pages show (the arm
// moved 2 deg in the muscle's direction, the patient says "enough", a pose recorded) and calls `moment`
// at named points so a caller can take screenshots. Never part of the clinical workflow.
//
// Threading: GUI thread only. It waits in nested event loops, so call it from a plain main() or a test.

#include "app/gui/setup_wizard.h"
#include "engine/common/result.h"

#include <functional>
#include <string>

namespace reachstim::tools {

struct TherapistPace {
  double read_page_s = 0.0;  // reading a new page before the first click
  double click_s = 0.0;      // from "the button can be pressed" to pressing it
  double react_s = 0.0;      // from seeing the motion / hearing "enough" to pressing the button
};

class ScriptedTherapist {
 public:
  using Moment = std::function<void(const char* name)>;

  // GUI thread. The wizard must be shown and on its first page.
  ScriptedTherapist(gui::SetupWizard& wizard, const TherapistPace& pace, Moment moment = {});

  // GUI thread. From the preflight page to Finish; the error says where it got stuck.
  Result<bool> runSetup();
  // GUI thread. Buttons pressed so far.
  int clicks() const { return clicks_; }

  // GUI thread. Runs the event loop until `done()` or `timeout_s` has passed; false on timeout.
  static bool waitFor(const std::function<bool()>& done, double timeout_s);

 private:
  Result<bool> press(QAbstractButton* button, double delay_s, const char* what);
  Result<bool> next(int expectedPage);
  Result<bool> thresholds();
  Result<bool> poses();
  Result<bool> shoulder();
  Result<bool> teachIn();
  void moment(const char* name) const;

  gui::SetupWizard& wizard_;
  TherapistPace pace_;
  Moment moment_;
  int clicks_ = 0;
};

}  // namespace reachstim::tools
