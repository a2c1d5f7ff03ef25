# RehaStim 1 over ScienceMode 1: the encoder and decoder.
reachstim_add_test(NAME tst_sm1_protocol SOURCES tst_sm1_protocol.cpp LIBRARIES reachstim::sciencemode1)
