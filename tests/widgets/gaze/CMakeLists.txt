reachstim_add_test(NAME tst_gaze_screen SOURCES tst_gaze_screen.cpp LIBRARIES reachstim::widgets LABELS gui)
