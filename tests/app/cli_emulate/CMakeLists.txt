# reachstim-cli emulate and trial on hardware (pseudo-terminals). The short cases, then the one whole
# drinking trial through the protocols (about a minute of wall clock).
reachstim_add_test(NAME tst_cli_emulate SOURCES tst_cli_emulate.cpp LIBRARIES reachstim::sciencemode1
                   LABELS sim TIMEOUT 300)
add_dependencies(tst_cli_emulate reachstim-cli)
reachstim_add_test(NAME tst_cli_emulate_trial SOURCES tst_cli_emulate_trial.cpp LABELS sim TIMEOUT 400)
# A wall-clock trial through real protocols: its 20 ms acknowledgement budget is a real-time claim, so it
# runs alone, not beside the other tests (CTest RUN_SERIAL).
set_tests_properties(tst_cli_emulate_trial PROPERTIES RUN_SERIAL TRUE)
add_dependencies(tst_cli_emulate_trial reachstim-cli)
