reachstim_engine_library(setup
  SOURCES
    pose_averager.cpp
    holding_check.cpp
    teach_recording.cpp
    threshold_procedure.cpp
    step_response_procedure.cpp
    pose_calibration_procedure.cpp
  DEPENDS reachstim::kinematics reachstim::identification reachstim::control)
