reachstim_add_test(NAME tst_supervisor SOURCES tst_supervisor.cpp LIBRARIES reachstim::safety LABELS unit)
reachstim_add_test(NAME tst_emergency_stop SOURCES tst_emergency_stop.cpp LIBRARIES reachstim::safety LABELS unit)
