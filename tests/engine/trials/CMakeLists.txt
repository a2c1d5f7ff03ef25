reachstim_add_test(NAME tst_trial_statistics SOURCES tst_trial_statistics.cpp LIBRARIES reachstim::trials LABELS unit)
