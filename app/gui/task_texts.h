#pragma once
// The words the clinician's application shows for the task machine's states, questions and the task
// files' text keys (resources/tasks/*.json "text"). Unknown keys are shown as they are.
// GUI thread (tr()).

#include "engine/tasks/task_state_machine.h"

#include <QString>

#include <string_view>

namespace reachstim::gui {

QString taskStateText(tasks::TaskState state);
QString questionText(tasks::Question question);
QString taskTextKey(std::string_view key);
// The movement names of the task files ("above_object" ...), as a person would say them.
QString movementText(std::string_view name);

}  // namespace reachstim::gui
