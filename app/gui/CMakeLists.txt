# The GUI's windows and wiring live in a library so tests drive the same code the executable runs.
add_library(reachstim_gui_lib STATIC
  device_status.cpp
  fault_drill_dialog.cpp
  gaze_link.cpp
  camera_feed.cpp
  gui_recording.cpp
  recording_panel.cpp
  results_panel.cpp
  bedside_controller.cpp
  session_dialog.cpp
  session_records.cpp
  setup_page_models.cpp
  setup_controller.cpp
  setup_tab.cpp
  setup_wizard.cpp
  task_texts.cpp
  trial_panel.cpp
  trial_recording.cpp
  trial_controller.cpp
  main_window.cpp
)
target_include_directories(reachstim_gui_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_gui_lib PUBLIC reachstim::engine reachstim::widgets reachstim::settings reachstim_link
                      reachstim_bedside reachstim_bedside_files reachstim_reports reachstim_storage
                      reachstim::tasks_io reachstim_i18n Qt6::Widgets)
set_target_properties(reachstim_gui_lib PROPERTIES AUTOMOC ON)

# The executable: the GUI library plus the one backends factory (the GUI library itself knows no backend).
qt_add_executable(reachstim main.cpp)
target_link_libraries(reachstim PRIVATE reachstim_gui_lib reachstim_backends)

# Progress over sessions: the patient's figures from the database, their plots, CSV and PDF export.
target_sources(reachstim_gui_lib PRIVATE progress_panel.cpp progress_tab.cpp)
target_link_libraries(reachstim_gui_lib PUBLIC reachstim_reports_pdf)
