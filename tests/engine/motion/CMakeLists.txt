reachstim_add_test(NAME tst_joint_activation SOURCES tst_joint_activation.cpp LIBRARIES reachstim::motion
                   LABELS unit TIMEOUT 30)
reachstim_add_test(NAME tst_tracker_correction SOURCES tst_tracker_correction.cpp LIBRARIES reachstim::motion
                   LABELS unit TIMEOUT 30)
# On the virtual patient (devices/sim); the calibration comes from patient_bench.h, not from app/.
foreach(name tst_shoulder_law_on_patient tst_rotation_law_on_patient tst_elbow_law_on_patient
        tst_sequential_mover tst_movement_learning tst_fatigue_watch)
  reachstim_add_test(NAME ${name} SOURCES ${name}.cpp
                     LIBRARIES reachstim::motion reachstim::setup reachstim::sim LABELS sim TIMEOUT 120)
endforeach()
