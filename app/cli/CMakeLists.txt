# reachstim-cli: the engine's computations and headless trials. Qt Core (JSON, files), plus Qt Gui for the two PDF
# commands (report, progress; see the end of this file); no Widgets.
add_library(reachstim_cli_lib STATIC
  cli_output.cpp
  command_options.cpp
  csv_table.cpp
)
target_include_directories(reachstim_cli_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_cli_lib PUBLIC reachstim::engine reachstim_bedside_files Qt6::Core)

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
  soak_command.cpp
)
target_link_libraries(reachstim-cli PRIVATE reachstim_cli_lib reachstim_trial_lib reachstim_i18n)

# The headless trial on the virtual patient, shared by the trial and study commands (and their tests).
add_library(reachstim_trial_lib STATIC
  trial_runner.cpp
  study_runner.cpp
  soak_check.cpp
  soak_runner.cpp
  hardware_trial.cpp
  database_recording.cpp
  database_session.cpp
)
target_link_libraries(reachstim_trial_lib PUBLIC reachstim_cli_lib reachstim_bedside reachstim_backends reachstim_reports
                      reachstim::tasks_io reachstim_storage reachstim_link)

# Recorded trials in the database (app/storage): export (app/reports) and db check.
target_sources(reachstim-cli PRIVATE export_command.cpp db_command.cpp)
target_link_libraries(reachstim-cli PRIVATE reachstim_storage reachstim_reports)

# The PDF session report and progress over sessions. They link Qt Gui (QPdfWriter and its fonts; no
# Widgets) and run under a QGuiApplication on the offscreen platform that main() makes for them only.
target_sources(reachstim-cli PRIVATE report_command.cpp progress_command.cpp stored_database.cpp)
target_link_libraries(reachstim-cli PRIVATE reachstim_reports_pdf)

# The virtual patient behind the real protocols on pseudo-terminals (app/emulator).
target_sources(reachstim-cli PRIVATE emulate_command.cpp)
target_link_libraries(reachstim-cli PRIVATE reachstim_emulator)
# Bench stimulation of one channel on a real stimulator (the backends factory's device specs).
target_sources(reachstim-cli PRIVATE stim_command.cpp)
# The colour-marker camera on a recorded sequence (devices/camera).
target_sources(reachstim-cli PRIVATE track_command.cpp)
target_link_libraries(reachstim-cli PRIVATE reachstim::camera)
