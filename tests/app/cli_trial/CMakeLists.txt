reachstim_add_test(NAME tst_cli_trial SOURCES tst_cli_trial.cpp LABELS sim TIMEOUT 300)
add_dependencies(tst_cli_trial reachstim-cli)
