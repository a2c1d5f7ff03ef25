reachstim_add_test(NAME tst_forward_kinematics SOURCES tst_forward_kinematics.cpp
                   LIBRARIES reachstim::kinematics LABELS unit)
reachstim_add_test(NAME tst_inverse_kinematics SOURCES tst_inverse_kinematics.cpp
                   LIBRARIES reachstim::kinematics LABELS unit)
reachstim_add_test(NAME tst_tracker_transform SOURCES tst_tracker_transform.cpp
                   LIBRARIES reachstim::kinematics LABELS unit)
reachstim_add_test(NAME tst_pose_calibration SOURCES tst_pose_calibration.cpp
                   LIBRARIES reachstim::kinematics LABELS unit)
