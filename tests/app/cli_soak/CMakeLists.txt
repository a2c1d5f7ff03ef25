# The soak's property check fed records that break it: each column sees the violation it names.
reachstim_add_test(NAME tst_soak_check SOURCES tst_soak_check.cpp LIBRARIES reachstim_trial_lib)

# reachstim-cli soak as CI runs it: a short soak, its files and the property; malformed options (exit 2).
reachstim_add_test(NAME tst_cli_soak SOURCES tst_cli_soak.cpp LABELS sim TIMEOUT 120)
add_dependencies(tst_cli_soak reachstim-cli)
