reachstim_add_test(NAME tst_monitor_view SOURCES tst_monitor_view.cpp LIBRARIES reachstim::widgets LABELS gui)
reachstim_add_test(NAME tst_progress_view SOURCES tst_progress_view.cpp LIBRARIES reachstim::widgets LABELS gui)
