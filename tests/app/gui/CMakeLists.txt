reachstim_add_test(NAME tst_main_window SOURCES tst_main_window.cpp LIBRARIES reachstim_gui_lib LABELS gui)
