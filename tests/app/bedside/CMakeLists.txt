reachstim_add_test(NAME tst_simulated_trial SOURCES tst_simulated_trial.cpp
                   LIBRARIES reachstim_backends reachstim::tasks_io LABELS sim)
reachstim_add_test(NAME tst_arm_system_safety SOURCES tst_arm_system_safety.cpp
                   LIBRARIES reachstim_backends reachstim::tasks_io LABELS sim TIMEOUT 60)
# Replaces the global operator new/delete and interposes malloc, so it is an executable of its own;
# exported symbols let it name the function behind a counted allocation.
reachstim_add_test(NAME tst_arm_system_allocations SOURCES tst_arm_system_allocations.cpp
                   LIBRARIES reachstim_backends reachstim::tasks_io LABELS sim TIMEOUT 90)
set_target_properties(tst_arm_system_allocations PROPERTIES ENABLE_EXPORTS ON)
reachstim_add_test(NAME tst_activity_loop SOURCES tst_activity_loop.cpp LIBRARIES reachstim_backends LABELS unit)
reachstim_add_test(NAME tst_setup_faults SOURCES tst_setup_faults.cpp LIBRARIES reachstim_backends LABELS sim TIMEOUT 120)
reachstim_add_test(NAME tst_supervised_step_estop SOURCES tst_supervised_step_estop.cpp LIBRARIES reachstim_bedside LABELS unit)
reachstim_add_test(NAME tst_arm_never_falls SOURCES tst_arm_never_falls.cpp
                   LIBRARIES reachstim_arm_drop_probe reachstim::tasks_io LABELS sim TIMEOUT 240)
reachstim_add_test(NAME tst_fault_schedule SOURCES tst_fault_schedule.cpp LIBRARIES reachstim_bedside LABELS unit)
