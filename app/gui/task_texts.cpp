#include "app/gui/task_texts.h"

#include <QCoreApplication>

namespace reachstim::gui {

namespace {
QString tr(const char* text) {
  return QCoreApplication::translate("TaskTexts", text);
}
}  // namespace

QString taskStateText(tasks::TaskState state) {
  using S = tasks::TaskState;
  switch (state) {
    case S::Unloaded:
      return tr("no task");
    case S::Standby:
      return tr("ready: waiting for START");
    case S::ConfirmingStart:
      return tr("confirming the start");
    case S::WaitingForMover:
      return tr("moving the arm");
    case S::WaitingForHandAction:
      return tr("waiting for the hand");
    case S::WaitingForConfirmation:
      return tr("waiting for GO or STOP");
    case S::Completed:
      return tr("completed");
    case S::Stopped:
      return tr("stopped by the user");
    case S::Aborted:
      return tr("aborted");
    case S::EmergencyStopped:
      return tr("EMERGENCY STOP");
  }
  return {};
}

QString questionText(tasks::Question question) {
  using Q = tasks::Question;
  switch (question) {
    case Q::None:
      return tr("nothing (the system is busy)");
    case Q::Start:
      return tr("select START");
    case Q::ConfirmCancel:
      return tr("confirm or cancel the task");
    case Q::GoStop:
      return tr("answer GO or STOP");
    case Q::HandAction:
      return tr("do the hand action, then report it done");
  }
  return {};
}

QString taskTextKey(std::string_view key) {
  static const struct {
    const char* key;
    const char* text;
  } kTexts[] = {
      {"drinking.grasp_cup", QT_TRANSLATE_NOOP("TaskTexts", "Grasp the cup handle.")},
      {"drinking.release_cup", QT_TRANSLATE_NOOP("TaskTexts", "Let go of the cup.")},
      {"drinking.finished", QT_TRANSLATE_NOOP("TaskTexts", "Finished drinking? GO puts the cup back.")},
      {"move_object.grasp", QT_TRANSLATE_NOOP("TaskTexts", "Grasp the object.")},
      {"move_object.release", QT_TRANSLATE_NOOP("TaskTexts", "Let go of the object.")},
      {"touch_body_spot.touch_now", QT_TRANSLATE_NOOP("TaskTexts", "Touch the spot now.")},
      {"hand.open", QT_TRANSLATE_NOOP("TaskTexts", "Open the hand.")},
      {"hand.close", QT_TRANSLATE_NOOP("TaskTexts", "Close the hand.")},
  };
  for (const auto& t : kTexts) {
    if (key == t.key) {
      return tr(t.text);
    }
  }
  return QString::fromUtf8(key.data(), static_cast<int>(key.size()));
}

QString movementText(std::string_view name) {
  QString text = QString::fromUtf8(name.data(), static_cast<int>(name.size()));
  text.replace('_', ' ');
  return text;
}

}  // namespace reachstim::gui
