reachstim_add_test(NAME tst_trial_files SOURCES tst_trial_files.cpp LIBRARIES reachstim_reports LABELS unit)
reachstim_add_test(NAME tst_csv_pandas SOURCES tst_csv_pandas.cpp LIBRARIES reachstim_reports LABELS unit)
# A stored trial or session written out as files, and the PDF session report.
reachstim_add_test(NAME tst_trial_export SOURCES tst_trial_export.cpp LIBRARIES reachstim_reports LABELS unit)
reachstim_add_test(NAME tst_session_report SOURCES tst_session_report.cpp LIBRARIES reachstim_reports_pdf
                   LABELS unit)
