reachstim_add_test(NAME tst_task_file SOURCES tst_task_file.cpp
                   LIBRARIES reachstim::tasks_io LABELS unit)
reachstim_add_test(NAME tst_shipped_tasks SOURCES tst_shipped_tasks.cpp
                   LIBRARIES reachstim::tasks_io LABELS unit)
