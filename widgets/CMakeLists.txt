# Reusable Qt widgets. No business logic: a widget shows a model and emits intents.
add_library(reachstim_widgets STATIC
  indicators/emergency_stop_button.cpp
)
add_library(reachstim::widgets ALIAS reachstim_widgets)
target_include_directories(reachstim_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(reachstim_widgets PUBLIC QCUSTOMPLOT_USE_LIBRARY)
target_link_libraries(reachstim_widgets PUBLIC reachstim::common Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6)
set_target_properties(reachstim_widgets PROPERTIES AUTOMOC ON)
