reachstim_add_test(NAME tst_task_validation SOURCES tst_task_validation.cpp
                   LIBRARIES reachstim::tasks LABELS unit)
reachstim_add_test(NAME tst_task_state_machine SOURCES tst_task_state_machine.cpp
                   LIBRARIES reachstim::tasks LABELS unit)
reachstim_add_test(NAME tst_task_machine_allocation SOURCES tst_task_machine_allocation.cpp
                   LIBRARIES reachstim::tasks LABELS unit)
