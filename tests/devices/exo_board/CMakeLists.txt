# The exoskeleton board's protocol (pure, no I/O) and the host against the board side on a pty.
reachstim_add_test(NAME tst_exoboard_protocol SOURCES tst_exoboard_protocol.cpp
                   LIBRARIES reachstim::exoboard_core)
reachstim_add_test(NAME tst_exoboard_link SOURCES tst_exoboard_link.cpp
                   LIBRARIES reachstim::exoboard reachstim::safety reachstim::pseudo_terminal LABELS unit)
reachstim_add_test(NAME tst_exoboard_board SOURCES tst_exoboard_board.cpp
                   LIBRARIES reachstim::exoboard_core)
