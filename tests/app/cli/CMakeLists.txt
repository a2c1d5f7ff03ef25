reachstim_add_test(NAME tst_cli_args SOURCES tst_cli_args.cpp LIBRARIES reachstim_cli_lib LABELS unit)
reachstim_add_test(NAME tst_csv_table SOURCES tst_csv_table.cpp LIBRARIES reachstim_cli_lib LABELS unit)
