reachstim_add_test(NAME tst_elided_label SOURCES tst_elided_label.cpp LIBRARIES reachstim::widgets LABELS gui)
