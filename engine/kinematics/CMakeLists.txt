# Exoskeleton kinematics (Klauer et al. 2014, section 2.4): forward/inverse kinematics, the tracker
# transform and the 9-parameter pose calibration.
reachstim_engine_library(kinematics
  SOURCES
    arm_geometry.cpp
    inverse_kinematics.cpp
    tracker_transform.cpp
    calibration_model.cpp
    pose_calibration.cpp
    calibration_poses.cpp
)
