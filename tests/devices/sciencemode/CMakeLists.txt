# The byte stuffing ScienceMode 2 and 3/4 share.
reachstim_add_test(NAME tst_byte_stuffing SOURCES tst_byte_stuffing.cpp LIBRARIES reachstim::sciencemode_framing)
