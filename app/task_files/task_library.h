#pragma once
// The tasks shipped with ReachStim (resources/tasks/*.json, compiled in under :/reachstim/tasks/),
// and editable copies that override them.

#include "engine/common/result.h"
#include "engine/tasks/task_definition.h"

#include <QString>
#include <QStringList>

namespace reachstim::task_files {

inline constexpr const char* kBuiltInTaskDir = ":/reachstim/tasks";

// Names of the built-in tasks, sorted ("alarm_button", "drinking", ...). Any thread; allocates.
QStringList builtInTaskNames();

// The built-in task `name` (":/reachstim/tasks/<name>.json"). Its "name" field must equal `name`.
// Any thread; allocates (not for the real-time tick).
Result<tasks::TaskDefinition> loadTaskResource(const QString& name);

// `<dir>/<name>.json` from the first of `overrideDirs` that has it (an edited copy), otherwise the
// built-in task. Its "name" field must equal `name`. Any thread; file I/O (not for the real-time tick).
Result<tasks::TaskDefinition> loadTask(const QString& name, const QStringList& overrideDirs);

// The built-in task a gaze-screen choice starts (Klauer et al. 2014, 2.1: the user fixates the object
// to interact with): the first task, in name order, whose first movement goes to the object or taught
// pose `targetId` ("cup" -> "drinking", "rest" -> "return_to_rest"). Empty when no task goes there.
// Any thread; allocates.
QString taskForGazeTarget(const QString& targetId);

}  // namespace reachstim::task_files
