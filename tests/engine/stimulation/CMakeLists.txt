reachstim_add_test(NAME tst_charge_mapping SOURCES tst_charge_mapping.cpp LIBRARIES reachstim::stimulation
                   LABELS unit)
reachstim_add_test(NAME tst_device_pulse SOURCES tst_device_pulse.cpp LIBRARIES reachstim::stimulation LABELS unit)
