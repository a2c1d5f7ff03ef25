reachstim_add_test(NAME tst_csv_table SOURCES tst_csv_table.cpp LIBRARIES reachstim_cli_lib LABELS unit)
reachstim_add_test(NAME tst_command_options SOURCES tst_command_options.cpp LIBRARIES reachstim_cli_lib
                   LABELS unit)
reachstim_add_test(NAME tst_cli_options SOURCES tst_cli_options.cpp LIBRARIES Qt6::Core LABELS unit)
add_dependencies(tst_cli_options reachstim-cli)
