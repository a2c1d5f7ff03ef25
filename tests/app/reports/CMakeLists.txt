reachstim_add_test(NAME tst_trial_files SOURCES tst_trial_files.cpp LIBRARIES reachstim_reports LABELS unit)
reachstim_add_test(NAME tst_csv_pandas SOURCES tst_csv_pandas.cpp LIBRARIES reachstim_reports LABELS unit)
