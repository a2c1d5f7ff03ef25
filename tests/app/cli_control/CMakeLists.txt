reachstim_add_test(NAME tst_cli_control SOURCES tst_cli_control.cpp LIBRARIES Qt6::Core LABELS unit)
add_dependencies(tst_cli_control reachstim-cli)
