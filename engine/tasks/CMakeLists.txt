# The task layer (paper section 2.1, the Central Controller): tasks as data, their validation, and the
# state machine that turns them into movement commands. Uses only the header-only movement vocabulary
# of engine/motion, so it does not link the mover.
reachstim_engine_library(tasks
  SOURCES
    task_definition.cpp
    task_validation.cpp
    task_state_machine.cpp
    task_state_names.cpp
)
