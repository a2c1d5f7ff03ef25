# reachstim-cli emulate and trial on hardware (pseudo-terminals). The short cases, then the one whole
# drinking trial through the protocols (about a minute of wall clock).
reachstim_add_test(NAME tst_cli_emulate SOURCES tst_cli_emulate.cpp LIBRARIES reachstim::sciencemode1
                   LABELS sim TIMEOUT 300)
add_dependencies(tst_cli_emulate reachstim-cli)
reachstim_add_test(NAME tst_cli_emulate_trial SOURCES tst_cli_emulate_trial.cpp LABELS sim TIMEOUT 400)
add_dependencies(tst_cli_emulate_trial reachstim-cli)
