#include "tools/scripted_therapist/scripted_therapist.h"

#include "widgets/wizard/pose_page.h"
#include "widgets/wizard/shoulder_page.h"
#include "widgets/wizard/teach_in_page.h"
#include "widgets/wizard/threshold_page.h"

#include <QAbstractButton>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QPushButton>
#include <QThread>

namespace reachstim::tools {

using gui::SetupWizard;

namespace {

constexpr double kStepTimeout_s = 120.0;  // one step of one procedure, real time included

QPushButton* named(QWidget* page, const char* name) {
  return page->findChild<QPushButton*>(name);
}

}  // namespace

ScriptedTherapist::ScriptedTherapist(SetupWizard& wizard, const TherapistPace& pace, Moment moment)
    : wizard_(wizard), pace_(pace), moment_(std::move(moment)) {}

bool ScriptedTherapist::waitFor(const std::function<bool()>& done, double timeout_s) {
  QElapsedTimer timer;
  timer.start();
  while (!done()) {
    if (timer.elapsed() > timeout_s * 1000.0) {
      return false;
    }
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    QThread::msleep(2);
  }
  return true;
}

void ScriptedTherapist::moment(const char* name) const {
  if (moment_) {
    moment_(name);
  }
}

Result<bool> ScriptedTherapist::press(QAbstractButton* button, double delay_s, const char* what) {
  if (!button || !waitFor([&] { return button->isEnabled() && button->isVisible(); }, kStepTimeout_s)) {
    return Error{std::string("the button '") + what + "' never became available"};
  }
  if (delay_s > 0.0) {
    waitFor([] { return false; }, delay_s);
    if (!button->isEnabled()) {
      return press(button, 0.0, what);  // the page changed its mind while the hand moved: wait again
    }
  }
  button->click();
  ++clicks_;
  return true;
}

Result<bool> ScriptedTherapist::next(int expectedPage) {
  auto pressed = press(wizard_.button(QWizard::NextButton), pace_.click_s, "Next");
  if (!pressed) {
    return pressed;
  }
  if (!waitFor([&] { return wizard_.currentId() == expectedPage; }, 5.0)) {
    return Error{"the wizard did not move on to page " + std::to_string(expectedPage)};
  }
  waitFor([] { return false; }, pace_.read_page_s);
  return true;
}

Result<bool> ScriptedTherapist::thresholds() {
  wizard::ThresholdPage* page = wizard_.thresholdPage();
  for (Muscle m : wizard::kThresholdOrder) {
    const int muscle = static_cast<int>(index(m));
    page->selectMuscle(muscle);
    for (const auto& [button, what] :
         {std::pair{"placeButton", "place"}, std::pair{"startButton", "start"}}) {
      if (auto ok = press(named(page, button), pace_.click_s, what); !ok) {
        return ok;
      }
    }
    if (!waitFor([&] { return page->model().rampingMuscle == muscle; }, kStepTimeout_s)) {
      return Error{"the ramp did not start"};
    }
    // As the headless set-up's therapist: the contraction seen, or 2 deg of motion, whichever first.
    if (!waitFor(
            [&] {
              const auto& model = page->model();
              return model.contractionVisible || model.moved_deg > 2.0 || model.patientSaysMax;
            },
            kStepTimeout_s)) {
      return Error{"no motion and no complaint"};
    }
    if (!page->model().patientSaysMax) {
      if (auto ok = press(named(page, "visibleButton"), pace_.react_s, "motion visible"); !ok) {
        return ok;
      }
      moment("thresholds_ramping");  // after the click: a slow observer must not shift the onset
    }
    // The patient's limit, the search limit, or the procedure's own end where the muscle slips its
    // locked brake (the maximum is then set: nothing to press).
    if (!waitFor(
            [&] {
              const auto& model = page->model();
              return model.patientSaysMax || model.atSearchLimit || model.rampingMuscle < 0;
            },
            kStepTimeout_s)) {
      return Error{"the patient never said enough"};
    }
    if (page->model().rampingMuscle >= 0) {
      if (auto ok = press(named(page, "maximumButton"), pace_.react_s, "maximum tolerated"); !ok) {
        return ok;
      }
    }
    if (!waitFor([&] { return page->model().rampingMuscle < 0; }, kStepTimeout_s)) {
      return Error{"the ramp did not end"};
    }
  }
  moment("thresholds_done");
  return page->model().complete ? Result<bool>(true) : Error{"thresholds incomplete"};
}

Result<bool> ScriptedTherapist::poses() {
  wizard::PosePage* page = wizard_.posePage();
  if (!waitFor([&] { return !page->model().poses.isEmpty(); }, 5.0)) {
    return Error{"no poses shown"};
  }
  const int count = static_cast<int>(page->model().poses.size());
  for (int i = 0; i < count; ++i) {
    page->selectPose(i);
    for (int attempt = 0; attempt < 3; ++attempt) {
      // The hands place the arm and let go (the pose records resting in the shells), or hold it when the
      // brakes could not hold it resting there.
      const wizard::Hands placed =
          page->model().poses[i].handHeld ? wizard::Hands::Holding : wizard::Hands::Off;
      if (auto ok = press(named(page, "guideButton"), pace_.click_s, "move the arm"); !ok) {
        return ok;
      }
      if (!waitFor([&] { return !page->model().pending && page->model().hands == placed; }, kStepTimeout_s)) {
        return Error{"the hands never placed the pose"};
      }
      if (auto ok = press(named(page, "recordButton"), pace_.click_s, "record"); !ok) {
        return ok;
      }
      const auto recordedOrFailed = [&] {
        const auto s = page->model().poses[i].state;
        return page->model().recording < 0 &&
               (s == wizard::PoseRow::State::Recorded || s == wizard::PoseRow::State::Failed);
      };
      if (!waitFor(recordedOrFailed, kStepTimeout_s)) {
        return Error{"the pose was not recorded"};
      }
      if (page->model().poses[i].state == wizard::PoseRow::State::Recorded) {
        break;
      }
      page->selectPose(i);  // the tracker missed the hand or the arm moved: record it again
    }
    if (i == count / 2) {
      moment("poses_half");
    }
  }
  if (!waitFor([&] { return page->model().hasFit || !page->model().fitError.isEmpty(); }, 10.0) ||
      !page->model().hasFit) {
    return Error{"the fit failed: " + page->model().fitError.toStdString()};
  }
  moment("poses_fit");
  return true;
}

Result<bool> ScriptedTherapist::shoulder() {
  wizard::ShoulderPage* page = wizard_.shoulderPage();
  for (const auto& [button, what] :
       {std::pair{"placeButton", "place"}, std::pair{"recordButton", "record"}}) {
    if (auto ok = press(named(page, button), pace_.click_s, what); !ok) {
      return ok;
    }
  }
  if (!waitFor([&] { return page->model().identified || !page->model().error.isEmpty(); }, kStepTimeout_s) ||
      !page->model().identified) {
    return Error{"identification failed: " + page->model().error.toStdString()};
  }
  moment("shoulder_identified");
  return press(named(page, "acceptButton"), pace_.react_s, "accept");
}

Result<bool> ScriptedTherapist::teachIn() {
  wizard::TeachInPage* page = wizard_.teachInPage();
  for (int which : {wizard::TeachInPage::kMouth, wizard::TeachInPage::kRest}) {
    const char* pose = which == wizard::TeachInPage::kMouth ? "mouth" : "rest";
    if (auto ok = press(named(page, qPrintable(QString("guide_%1").arg(pose))), pace_.click_s, "guide");
        !ok) {
      return ok;
    }
    if (auto ok = press(named(page, qPrintable(QString("teach_%1").arg(pose))), pace_.click_s, "teach");
        !ok) {
      return ok;
    }
    if (!waitFor([&] { return page->model().taught[static_cast<std::size_t>(which)]; }, kStepTimeout_s)) {
      return Error{std::string("the ") + pose + " pose was not taught"};
    }
  }
  moment("teach_in_done");
  return true;
}

Result<bool> ScriptedTherapist::runSetup() {
  waitFor([] { return false; }, pace_.read_page_s);
  const std::pair<int, Result<bool> (ScriptedTherapist::*)()> steps[] = {
      {SetupWizard::kThresholds, &ScriptedTherapist::thresholds},
      {SetupWizard::kPoses, &ScriptedTherapist::poses},
      {SetupWizard::kShoulder, &ScriptedTherapist::shoulder},
      {SetupWizard::kTeachIn, &ScriptedTherapist::teachIn},
  };
  for (const auto& [page, step] : steps) {
    if (auto ok = next(page); !ok) {
      return ok;
    }
    if (auto ok = (this->*step)(); !ok) {
      return ok;
    }
  }
  if (auto ok = next(SetupWizard::kSummary); !ok) {
    return ok;
  }
  moment("summary");
  return press(wizard_.button(QWizard::FinishButton), pace_.click_s, "Finish");
}

}  // namespace reachstim::tools
