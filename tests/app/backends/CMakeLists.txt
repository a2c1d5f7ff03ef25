# The backends factory's device specs (the virtual patient with the exoskeleton board on a pty).
reachstim_add_test(NAME tst_exoskeleton_spec SOURCES tst_exoskeleton_spec.cpp
                   LIBRARIES reachstim_backends reachstim::exoboard util LABELS sim)
