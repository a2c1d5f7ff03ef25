reachstim_add_test(NAME tst_cli_trial SOURCES tst_cli_trial.cpp LABELS sim TIMEOUT 300)
add_dependencies(tst_cli_trial reachstim-cli)

# The same files under a German C locale (decimal comma): generates de_DE.UTF-8 as root when missing.
reachstim_add_test(NAME tst_cli_trial_locale SOURCES tst_cli_trial_locale.cpp LABELS sim TIMEOUT 300)
add_dependencies(tst_cli_trial_locale reachstim-cli)

# The fault matrix: every --fault kind at three moments of a trial, checked from the written files.
reachstim_add_test(NAME tst_cli_faults SOURCES tst_cli_faults.cpp LABELS sim TIMEOUT 300)
add_dependencies(tst_cli_faults reachstim-cli)
