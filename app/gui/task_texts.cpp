#include "app/gui/task_texts.h"

#include <QCoreApplication>

#include <string>

namespace reachstim::gui {

namespace {

// lupdate reads the literal context of QCoreApplication::translate(); a local tr() helper would put
// these texts under the namespace's name instead of "TaskTexts".
constexpr const char* kContext = "TaskTexts";

struct KeyedText {
  const char* key;
  const char* text;
};

// The task files' "text" keys, and the defaults of hand steps without one.
constexpr KeyedText kTextKeys[] = {
    {"drinking.grasp_cup", QT_TRANSLATE_NOOP("TaskTexts", "Grasp the cup handle.")},
    {"drinking.release_cup", QT_TRANSLATE_NOOP("TaskTexts", "Let go of the cup.")},
    {"drinking.finished", QT_TRANSLATE_NOOP("TaskTexts", "Finished drinking? GO puts the cup back.")},
    {"move_object.grasp", QT_TRANSLATE_NOOP("TaskTexts", "Grasp the object.")},
    {"move_object.release", QT_TRANSLATE_NOOP("TaskTexts", "Let go of the object.")},
    {"touch_body_spot.touch_now", QT_TRANSLATE_NOOP("TaskTexts", "Touch the spot now.")},
    {"hand.open", QT_TRANSLATE_NOOP("TaskTexts", "Open the hand.")},
    {"hand.close", QT_TRANSLATE_NOOP("TaskTexts", "Close the hand.")},
};

// The task files' "title"s: the source text is the title itself.
constexpr const char* kTitles[] = {
    QT_TRANSLATE_NOOP("TaskTexts", "Drink from a cup"),
    QT_TRANSLATE_NOOP("TaskTexts", "Move an object on the table"),
    QT_TRANSLATE_NOOP("TaskTexts", "Push the alarm button"),
    QT_TRANSLATE_NOOP("TaskTexts", "Touch a spot on the body"),
    QT_TRANSLATE_NOOP("TaskTexts", "Return the arm to rest"),
};

// The task files' movement names. The names themselves are a contract (trial report column); only
// what the screen shows is translated.
constexpr KeyedText kMovements[] = {
    {"above_button", QT_TRANSLATE_NOOP("TaskTexts", "above the button")},
    {"above_object", QT_TRANSLATE_NOOP("TaskTexts", "above the object")},
    {"above_table", QT_TRANSLATE_NOOP("TaskTexts", "above the table")},
    {"above_target", QT_TRANSLATE_NOOP("TaskTexts", "above the target")},
    {"approach", QT_TRANSLATE_NOOP("TaskTexts", "approach")},
    {"back_up", QT_TRANSLATE_NOOP("TaskTexts", "back up")},
    {"leave", QT_TRANSLATE_NOOP("TaskTexts", "leave")},
    {"lift", QT_TRANSLATE_NOOP("TaskTexts", "lift")},
    {"mouth", QT_TRANSLATE_NOOP("TaskTexts", "mouth")},
    {"object", QT_TRANSLATE_NOOP("TaskTexts", "object")},
    {"place", QT_TRANSLATE_NOOP("TaskTexts", "place")},
    {"press", QT_TRANSLATE_NOOP("TaskTexts", "press")},
    {"rest", QT_TRANSLATE_NOOP("TaskTexts", "rest")},
    {"retract", QT_TRANSLATE_NOOP("TaskTexts", "retract")},
    {"touch", QT_TRANSLATE_NOOP("TaskTexts", "touch")},
};

QString fromView(std::string_view s) {
  return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

template <std::size_t N>
const KeyedText* find(const KeyedText (&list)[N], std::string_view key) {
  for (const auto& t : list) {
    if (key == t.key) {
      return &t;
    }
  }
  return nullptr;
}

}  // namespace

QString taskStateText(tasks::TaskState state) {
  using S = tasks::TaskState;
  switch (state) {
    case S::Unloaded:
      return QCoreApplication::translate("TaskTexts", "no task");
    case S::Standby:
      return QCoreApplication::translate("TaskTexts", "ready: waiting for START");
    case S::ConfirmingStart:
      return QCoreApplication::translate("TaskTexts", "confirming the start");
    case S::WaitingForMover:
      return QCoreApplication::translate("TaskTexts", "moving the arm");
    case S::WaitingForHandAction:
      return QCoreApplication::translate("TaskTexts", "waiting for the hand");
    case S::WaitingForConfirmation:
      return QCoreApplication::translate("TaskTexts", "waiting for GO or STOP");
    case S::Completed:
      return QCoreApplication::translate("TaskTexts", "completed");
    case S::Stopped:
      return QCoreApplication::translate("TaskTexts", "stopped by the user");
    case S::Aborted:
      return QCoreApplication::translate("TaskTexts", "aborted");
    case S::EmergencyStopped:
      return QCoreApplication::translate("TaskTexts", "EMERGENCY STOP");
  }
  return {};
}

QString trialOutcomeText(trials::TrialOutcome outcome) {
  switch (outcome) {
    case trials::TrialOutcome::Completed:
      return QCoreApplication::translate("TaskTexts", "completed");
    case trials::TrialOutcome::Aborted:
      return QCoreApplication::translate("TaskTexts", "aborted");
    case trials::TrialOutcome::EmergencyStop:
      return QCoreApplication::translate("TaskTexts", "emergency stop");
    case trials::TrialOutcome::Interrupted:
      return QCoreApplication::translate("TaskTexts", "interrupted");
  }
  return QString::fromUtf8(trials::name(outcome));
}

QString emergencyStopSourceText(EStopSource source) {
  switch (source) {
    case EStopSource::Button:
      return QCoreApplication::translate("TaskTexts", "emergency button");
    case EStopSource::GazeIcon:
      return QCoreApplication::translate("TaskTexts", "gaze screen's emergency icon");
    case EStopSource::Keyboard:
      return QCoreApplication::translate("TaskTexts", "keyboard");
    case EStopSource::Udp:
      return QCoreApplication::translate("TaskTexts", "network stop message");
    case EStopSource::Software:
      return QCoreApplication::translate("TaskTexts", "software");
  }
  return QString::fromUtf8(name(source));
}

QString questionText(tasks::Question question) {
  using Q = tasks::Question;
  switch (question) {
    case Q::None:
      return QCoreApplication::translate("TaskTexts", "nothing (the system is busy)");
    case Q::Start:
      return QCoreApplication::translate("TaskTexts", "select START");
    case Q::ConfirmCancel:
      return QCoreApplication::translate("TaskTexts", "confirm or cancel the task");
    case Q::GoStop:
      return QCoreApplication::translate("TaskTexts", "answer GO or STOP");
    case Q::HandAction:
      return QCoreApplication::translate("TaskTexts", "do the hand action, then report it done");
  }
  return {};
}

QString taskTextKey(std::string_view key) {
  const KeyedText* t = find(kTextKeys, key);
  return t ? QCoreApplication::translate(kContext, t->text) : fromView(key);
}

QString taskTitleText(std::string_view title) {
  return isKnownTaskTitle(title) ? QCoreApplication::translate(kContext, std::string(title).c_str())
                                 : fromView(title);
}

QString movementText(std::string_view name) {
  if (const KeyedText* t = find(kMovements, name)) {
    return QCoreApplication::translate(kContext, t->text);
  }
  QString text = fromView(name);
  text.replace('_', ' ');
  return text;
}

bool isKnownTaskTextKey(std::string_view key) {
  return find(kTextKeys, key) != nullptr;
}

bool isKnownTaskTitle(std::string_view title) {
  for (const char* t : kTitles) {
    if (title == t) {
      return true;
    }
  }
  return false;
}

bool isKnownMovement(std::string_view name) {
  return find(kMovements, name) != nullptr;
}

}  // namespace reachstim::gui
