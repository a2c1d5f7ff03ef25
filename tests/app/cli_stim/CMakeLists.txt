# reachstim-cli stim against the fake RehaStim 1 (tests/devices/sciencemode1) on a pseudo-terminal.
reachstim_add_test(NAME tst_cli_stim SOURCES tst_cli_stim.cpp LIBRARIES reachstim_fake_rehastim1 Qt6::Core
                   LABELS sim TIMEOUT 120)
add_dependencies(tst_cli_stim reachstim-cli)
