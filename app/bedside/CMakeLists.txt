# The bedside layer: what runs a bedside session without knowing the front end or the backend. The one
# supervised step, the trial tick (ArmSystem), the set-up and trial activities and the loop that drives
# them, the headless set-up and trial. Qt-free (checked below); it sees devices only through
# devices/interfaces and the Backends bundle (backends.h), made by app/backends.
add_library(reachstim_bedside STATIC
  activity.cpp
  activity_loop.cpp
  arm_system.cpp
  fault_schedule.cpp
  headless_bedside.cpp
  placement_brakes.cpp
  setup_activities.cpp
  simulated_hands.cpp
  simulated_setup.cpp
  headless_trial.cpp
  live_fault_drill.cpp
  simulated_user.cpp
  stop_reactions.cpp
  threshold_poses.cpp
  supervised_activity.cpp
  supervised_step.cpp
  trial_activity.cpp
)
target_include_directories(reachstim_bedside PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_bedside PUBLIC reachstim::engine reachstim::device_interfaces)
set_target_properties(reachstim_bedside PROPERTIES AUTOMOC OFF)

# The layer's files: calibration.json and the stored calibration (Qt Core's JSON), read and written by
# both front ends.
add_library(reachstim_bedside_files STATIC
  files/calibration_json.cpp
  files/json_values.cpp
  files/kinematics_json.cpp
)
target_link_libraries(reachstim_bedside_files PUBLIC reachstim_bedside reachstim_storage Qt6::Core)

# The tick side stays Qt-free and backend-free: fail the configure step if it links Qt or the simulator.
get_target_property(bedside_links reachstim_bedside LINK_LIBRARIES)
foreach(lib ${bedside_links})
  if(lib MATCHES "^Qt6::|reachstim::sim|reachstim_sim")
    message(FATAL_ERROR "reachstim_bedside must not link ${lib} (app/bedside is Qt-free and backend-free)")
  endif()
endforeach()
