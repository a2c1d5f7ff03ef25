# The session layer: the task tick that wires devices to the engine (ArmSystem), and the simulated
# bedside (set-up and trials on the virtual patient) used by the headless tool, the GUI and tests.
add_library(reachstim_app_session STATIC
  arm_system.cpp
  bedside.cpp
  simulated_setup.cpp
  simulated_trial.cpp
)
target_include_directories(reachstim_app_session PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_app_session PUBLIC reachstim::engine reachstim::device_interfaces reachstim::sim)
