# reachstim-cli: the engine's computations and headless trials. Qt Core only (JSON, files); no Widgets.
add_library(reachstim_cli_lib STATIC
  cli_args.cpp
  cli_output.cpp
  csv_table.cpp
  kinematics_json.cpp
)
target_include_directories(reachstim_cli_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_cli_lib PUBLIC reachstim::engine Qt6::Core)

# Each command lives in its own <name>_command.cpp and registers itself in commands.cpp.
add_executable(reachstim-cli
  main.cpp
  commands.cpp
  identify_command.cpp
  design_command.cpp
  fk_command.cpp
  ik_command.cpp
  calibrate_command.cpp
  trial_command.cpp
  study_command.cpp
)
target_link_libraries(reachstim-cli PRIVATE reachstim_cli_lib reachstim_trial_lib)

# The headless trial on the virtual patient, shared by the trial and study commands (and their tests).
add_library(reachstim_trial_lib STATIC
  trial_runner.cpp
  calibration_json.cpp
  database_recording.cpp
)
target_link_libraries(reachstim_trial_lib PUBLIC reachstim_cli_lib reachstim_app_session reachstim_reports
                      reachstim::tasks_io reachstim_storage)

# Recorded trials in the database (app/storage): export and db check.
target_sources(reachstim-cli PRIVATE export_command.cpp db_command.cpp)
target_link_libraries(reachstim-cli PRIVATE reachstim_storage reachstim_reports)
