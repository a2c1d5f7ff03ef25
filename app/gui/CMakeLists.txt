# The GUI's windows and wiring live in a library so tests drive the same code the executable runs.
add_library(reachstim_gui_lib STATIC
  activity.cpp
  device_status.cpp
  fast_runner.cpp
  gaze_link.cpp
  gui_recording.cpp
  language.cpp
  recording_panel.cpp
  results_panel.cpp
  scripted_therapist.cpp
  session_controller.cpp
  session_dialog.cpp
  session_loop.cpp
  session_records.cpp
  setup_activities.cpp
  setup_page_models.cpp
  setup_session.cpp
  setup_tab.cpp
  setup_wizard.cpp
  simulated_hands.cpp
  simulated_user.cpp
  supervised_activity.cpp
  task_texts.cpp
  trial_activity.cpp
  trial_panel.cpp
  trial_recording.cpp
  trial_session.cpp
  main_window.cpp
)
target_include_directories(reachstim_gui_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_gui_lib PUBLIC reachstim::engine reachstim::widgets reachstim::settings
                      reachstim_app_session reachstim_trial_lib reachstim_reports reachstim::tasks_io Qt6::Widgets)
set_target_properties(reachstim_gui_lib PROPERTIES AUTOMOC ON)

# German and Italian, embedded at :/i18n/reachstim_<lang>.qm (app/gui/language.h). The build only runs
# lrelease; scripts/update-translations.sh (or `ninja update_translations`) refreshes the .ts files.
file(GLOB_RECURSE reachstim_tr_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/*.cpp
     ${PROJECT_SOURCE_DIR}/app/*.h ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.h)
qt_add_translations(reachstim_gui_lib
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/reachstim_de.ts ${PROJECT_SOURCE_DIR}/translations/reachstim_it.ts
  SOURCES ${reachstim_tr_sources}
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
  LUPDATE_OPTIONS -no-obsolete -locations none
  RESOURCE_PREFIX /i18n)

qt_add_executable(reachstim main.cpp)
target_link_libraries(reachstim PRIVATE reachstim_gui_lib)

# PNGs of every screen for the README (docs/screenshots/), with a scripted therapist on the virtual patient.
qt_add_executable(reachstim-screenshots screenshots_main.cpp)
target_link_libraries(reachstim-screenshots PRIVATE reachstim_gui_lib)

# Progress over sessions: the patient's figures from the database, their plots, CSV and PDF export.
target_sources(reachstim_gui_lib PRIVATE progress_panel.cpp progress_tab.cpp)
target_link_libraries(reachstim_gui_lib PUBLIC reachstim_reports_pdf)
