reachstim_engine_library(motion
  SOURCES
    joint_activation.cpp
    shoulder_law.cpp
    rotation_law.cpp
    elbow_law.cpp
    sequential_mover.cpp
  DEPENDS reachstim::kinematics reachstim::control)
