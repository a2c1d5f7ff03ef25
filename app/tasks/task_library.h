#pragma once
// The tasks shipped with ReachStim (resources/tasks/*.json, compiled in under :/reachstim/tasks/),
// and editable copies that override them.

#include "engine/common/result.h"
#include "engine/tasks/task_definition.h"

#include <QString>
#include <QStringList>

namespace reachstim::tasks {

inline constexpr const char* kBuiltInTaskDir = ":/reachstim/tasks";

// Names of the built-in tasks, sorted ("alarm_button", "drinking", ...). Any thread; allocates.
QStringList builtInTaskNames();

// The built-in task `name` (":/reachstim/tasks/<name>.json"). Its "name" field must equal `name`.
// Any thread; allocates (not for the real-time tick).
Result<TaskDefinition> loadTaskResource(const QString& name);

// `<dir>/<name>.json` from the first of `overrideDirs` that has it (an edited copy), otherwise the
// built-in task. Its "name" field must equal `name`. Any thread; file I/O (not for the real-time tick).
Result<TaskDefinition> loadTask(const QString& name, const QStringList& overrideDirs);

}  // namespace reachstim::tasks
