# The GUI's windows and wiring live in a library so tests drive the same code the executable runs.
add_library(reachstim_gui_lib STATIC
  main_window.cpp
)
target_include_directories(reachstim_gui_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_gui_lib PUBLIC reachstim::engine reachstim::widgets Qt6::Widgets)

qt_add_executable(reachstim main.cpp)
target_link_libraries(reachstim PRIVATE reachstim_gui_lib)
