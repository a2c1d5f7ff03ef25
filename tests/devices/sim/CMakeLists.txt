# Virtual patient tests (label sim): physics, muscles, sensors and faults under the virtual clock,
# and the engine's identification and kinematic calibration run on the simulated cohort.
reachstim_add_test(NAME tst_sim_geometry SOURCES tst_sim_geometry.cpp
                   LIBRARIES reachstim::sim reachstim::kinematics LABELS sim)
reachstim_add_test(NAME tst_sim_brakes SOURCES tst_sim_brakes.cpp LIBRARIES reachstim::sim LABELS sim)
reachstim_add_test(NAME tst_sim_muscles SOURCES tst_sim_muscles.cpp LIBRARIES reachstim::sim LABELS sim)
reachstim_add_test(NAME tst_sim_step_identification SOURCES tst_sim_step_identification.cpp
                   LIBRARIES reachstim::sim reachstim::identification LABELS sim)
reachstim_add_test(NAME tst_sim_kinematic_calibration SOURCES tst_sim_kinematic_calibration.cpp
                   LIBRARIES reachstim::sim reachstim::kinematics LABELS sim)
reachstim_add_test(NAME tst_sim_sensors_faults SOURCES tst_sim_sensors_faults.cpp LIBRARIES reachstim::sim
                   LABELS sim)
reachstim_add_test(NAME tst_sim_subjects SOURCES tst_sim_subjects.cpp LIBRARIES reachstim::sim LABELS sim)
reachstim_add_test(NAME tst_sim_session_variation SOURCES tst_sim_session_variation.cpp LIBRARIES reachstim::sim LABELS sim)
