# Reusable Qt widgets. No business logic: a widget shows a model and emits intents.
add_library(reachstim_widgets STATIC
  indicators/emergency_stop_button.cpp
  indicators/elided_label.cpp
  indicators/screen_number.cpp
  plots/monitor_view.cpp
  plots/event_markers.cpp
  plots/progress_view.cpp
  arm_view/arm_view.cpp
  gaze/gaze_screen.cpp
  gaze/gaze_screen_paint.cpp
  wizard/setup_page.cpp
  wizard/intro_pages.cpp
  wizard/threshold_page.cpp
  wizard/placement_control.cpp
  wizard/pose_page.cpp
  wizard/pose_coverage_view.cpp
  wizard/shoulder_page.cpp
  wizard/teach_in_page.cpp
)
add_library(reachstim::widgets ALIAS reachstim_widgets)
target_include_directories(reachstim_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(reachstim_widgets PUBLIC QCUSTOMPLOT_USE_LIBRARY)
target_link_libraries(reachstim_widgets PUBLIC reachstim::common reachstim::kinematics reachstim::gaze Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6)
set_target_properties(reachstim_widgets PROPERTIES AUTOMOC ON)
