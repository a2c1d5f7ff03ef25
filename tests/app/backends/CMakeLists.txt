# The backends factory's --stimulator spec (the RehaStim 1 against the fake device of tests/devices).
reachstim_add_test(NAME tst_stimulator_spec SOURCES tst_stimulator_spec.cpp
                   LIBRARIES reachstim_backends reachstim_fake_rehastim1 LABELS sim)
