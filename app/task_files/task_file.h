#pragma once
// Task files (resources/tasks/README.md, format "reachstim-task" version 1) -> TaskDefinition.
// Degrees in the file become radians. Every error names the file and, inside a step, "steps[<i>]".
// The parsed task is also validated (engine/tasks/task_validation.h).

#include "engine/common/result.h"
#include "engine/tasks/task_definition.h"

#include <QByteArray>
#include <QString>

namespace reachstim::task_files {

inline constexpr const char* kTaskFileFormat = "reachstim-task";
inline constexpr int kTaskFileVersion = 1;

// Parses and validates the JSON text of a task file; `source` names it in errors.
// Any thread; allocates (not for the real-time tick).
Result<tasks::TaskDefinition> parseTaskJson(const QByteArray& json, const QString& source);

// Reads, parses and validates one task file (a path on disk or a ":/" resource path).
// Any thread; file I/O (not for the real-time tick).
Result<tasks::TaskDefinition> loadTaskFile(const QString& path);

}  // namespace reachstim::task_files
