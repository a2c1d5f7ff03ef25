reachstim_add_test(NAME tst_arx_identification SOURCES tst_arx_identification.cpp
                   LIBRARIES reachstim::identification LABELS unit)
