reachstim_add_test(NAME tst_wizard_pages SOURCES tst_wizard_pages.cpp LIBRARIES reachstim::widgets LABELS gui)
