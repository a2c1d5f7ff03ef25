reachstim_add_test(NAME tst_cli_track SOURCES tst_cli_track.cpp LIBRARIES Qt6::Core LABELS unit)
add_dependencies(tst_cli_track reachstim-cli)
