reachstim_add_test(NAME tst_trial_statistics SOURCES tst_trial_statistics.cpp LIBRARIES reachstim::trials LABELS unit)
reachstim_add_test(NAME tst_trial_success SOURCES tst_trial_success.cpp LIBRARIES reachstim::trials LABELS unit)
reachstim_add_test(NAME tst_lock_metrics SOURCES tst_lock_metrics.cpp LIBRARIES reachstim::trials LABELS unit)
