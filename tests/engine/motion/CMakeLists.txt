reachstim_add_test(NAME tst_joint_activation SOURCES tst_joint_activation.cpp LIBRARIES reachstim::motion
                   LABELS unit TIMEOUT 30)
# On the virtual patient (devices/sim); the calibration comes from patient_bench.h, not from app/.
reachstim_add_test(NAME tst_joint_laws_on_patient SOURCES tst_joint_laws_on_patient.cpp
                   LIBRARIES reachstim::motion reachstim::setup reachstim::sim LABELS sim TIMEOUT 120)
reachstim_add_test(NAME tst_sequential_mover SOURCES tst_sequential_mover.cpp
                   LIBRARIES reachstim::motion reachstim::setup reachstim::sim LABELS sim TIMEOUT 120)
