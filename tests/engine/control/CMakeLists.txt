reachstim_add_test(NAME tst_pole_placement SOURCES tst_pole_placement.cpp LIBRARIES reachstim::control LABELS unit)
reachstim_add_test(NAME tst_rst_controller SOURCES tst_rst_controller.cpp LIBRARIES reachstim::control LABELS unit)
reachstim_add_test(NAME tst_cosine_reference SOURCES tst_cosine_reference.cpp LIBRARIES reachstim::control
                   LABELS unit)
reachstim_add_test(NAME tst_sign_integral SOURCES tst_sign_integral.cpp LIBRARIES reachstim::control LABELS unit)
