#pragma once
// The words the clinician's application shows for the task machine's states, questions and the task
// files' texts (resources/tasks/*.json: "text" keys, "title", movement names). Unknown keys are shown as
// they are. Every text is in translation context "TaskTexts"; the task files' words are listed in
// task_texts.cpp with QT_TRANSLATE_NOOP so that lupdate sees them (it cannot read JSON), and
// tests/app/translations checks that the list covers every shipped task file.
// GUI thread (translations), except the isKnown* queries (any thread).

#include "engine/safety/emergency_stop.h"
#include "engine/tasks/task_state_machine.h"
#include "engine/trials/trial_record.h"

#include <QString>

#include <string_view>

namespace reachstim::gui {

QString taskStateText(tasks::TaskState state);
QString questionText(tasks::Question question);
// A trial's outcome as the status line and the header say it ("emergency stop").
QString trialOutcomeText(trials::TrialOutcome outcome);
// Who raised the emergency stop, as the status message says it ("Emergency stop (keyboard): ...").
QString emergencyStopSourceText(EStopSource source);
QString taskTextKey(std::string_view key);
// A task file's "title" ("Drink from a cup"), translated.
QString taskTitleText(std::string_view title);
// The movement names of the task files ("above_object" ...), as a person would say them.
QString movementText(std::string_view name);

// Whether the lists above hold this text key / title / movement name (for the test that keeps them in
// step with resources/tasks/*.json).
bool isKnownTaskTextKey(std::string_view key);
bool isKnownTaskTitle(std::string_view title);
bool isKnownMovement(std::string_view name);

}  // namespace reachstim::gui
