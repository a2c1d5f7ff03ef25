# Pulse charge <-> pulse width and current amplitude (paper section 2.3).
reachstim_engine_library(stimulation SOURCES charge_mapping.cpp device_pulse.cpp)
