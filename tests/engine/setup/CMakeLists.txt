reachstim_add_test(NAME tst_pose_averager SOURCES tst_pose_averager.cpp LIBRARIES reachstim::setup LABELS unit)
reachstim_add_test(NAME tst_threshold_procedure SOURCES tst_threshold_procedure.cpp LIBRARIES reachstim::setup
                   LABELS unit)
reachstim_add_test(NAME tst_step_response_procedure SOURCES tst_step_response_procedure.cpp
                   LIBRARIES reachstim::setup LABELS unit)
reachstim_add_test(NAME tst_pose_calibration_procedure SOURCES tst_pose_calibration_procedure.cpp
                   LIBRARIES reachstim::setup LABELS unit)
reachstim_add_test(NAME tst_holding_check SOURCES tst_holding_check.cpp LIBRARIES reachstim::setup LABELS unit)
