#pragma once
// Validate before you run (STYLE.md item 11): const checks with no side effects. Problems name the
// step as "steps[<index>]" (0-based, the index in the task file's "steps" array).

#include "engine/common/result.h"
#include "engine/tasks/task_context.h"
#include "engine/tasks/task_definition.h"

#include <numbers>
#include <string>
#include <vector>

namespace reachstim::tasks {

struct Valid {};  // the value of a successful validation

inline constexpr double kMaxOffsetM = 1.0;  // longer offsets than an arm's reach are typos
inline constexpr double kMaxAngleChangeRad = std::numbers::pi;  // |delta| <= 180 deg

// Structural problems: empty task, no movements, bad or duplicate names, a relative target referring
// to a missing, later or own movement, a STOP jump to a missing movement or past a movement a later
// relative target needs, non-finite or implausible numbers. Empty when the task is sound.
// Any thread; allocates (set-up only).
std::vector<std::string> structuralProblems(const TaskDefinition& task);

// structuralProblems() plus every pose and object the task names missing from `context`, and
// non-finite taught angles. Call it before offering START. Any thread; allocates (set-up only).
std::vector<std::string> preflightProblems(const TaskDefinition& task, const TaskContext& context);

// The structural problems joined by "; ", or Valid. Any thread; allocates (set-up only).
Result<Valid> validate(const TaskDefinition& task);

// The preflight problems joined by "; ", or Valid. Any thread; allocates (set-up only).
Result<Valid> validate(const TaskDefinition& task, const TaskContext& context);

// True for names made of ASCII letters, digits, '_' and '-' (safe in files and report columns).
// Any thread; real-time safe.
bool isValidName(const std::string& name);

}  // namespace reachstim::tasks
