reachstim_add_test(NAME tst_supervisor SOURCES tst_supervisor.cpp LIBRARIES reachstim::safety LABELS unit)
