# RehaMove 3 over ScienceMode 4: the protocol against the notes' test vectors, the frame finder, and the
# backend against a fake device on a pseudo-terminal (fake_rehamove3).
reachstim_add_test(NAME tst_sm4_protocol SOURCES tst_sm4_protocol.cpp LIBRARIES reachstim::sciencemode4)
reachstim_add_test(NAME tst_sm4_frame_finder SOURCES tst_sm4_frame_finder.cpp LIBRARIES reachstim::sciencemode4)
