# The Pupil Core client (devices/eye_tracker) against the fake Pupil of tests/support/fake_pupil.h.
reachstim_add_test(NAME tst_pupil_client SOURCES tst_pupil_client.cpp LIBRARIES reachstim::pupil msgpackc-cxx
                   LABELS unit)
