reachstim_add_test(NAME tst_arm_view SOURCES tst_arm_view.cpp LIBRARIES reachstim::widgets LABELS gui)
