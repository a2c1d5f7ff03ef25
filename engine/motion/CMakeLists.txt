reachstim_engine_library(motion
  SOURCES
    joint_activation.cpp
    shoulder_law.cpp
    rotation_law.cpp
    elbow_law.cpp
    sequential_mover.cpp
    movement_learning.cpp
    fatigue_watch.cpp
    tracker_correction.cpp
  DEPENDS reachstim::kinematics reachstim::control reachstim::identification)
