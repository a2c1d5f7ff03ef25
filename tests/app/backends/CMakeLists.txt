# The backends factory's --stimulator spec (the RehaStim 1 and 2 against the fake devices of tests/devices).
reachstim_add_test(NAME tst_stimulator_spec SOURCES tst_stimulator_spec.cpp
                   LIBRARIES reachstim_backends reachstim_fake_rehastim1 reachstim_fake_rehastim2
                             reachstim_fake_rehamove3 LABELS sim)
# The backends factory's device specs (the virtual patient with the exoskeleton board on a pty).
reachstim_add_test(NAME tst_exoskeleton_spec SOURCES tst_exoskeleton_spec.cpp
                   LIBRARIES reachstim_backends reachstim::exoboard reachstim_board_on_pty LABELS sim)
# The --gaze spec (mouse, or Pupil Core against the fake Pupil).
reachstim_add_test(NAME tst_gaze_spec SOURCES tst_gaze_spec.cpp LIBRARIES reachstim_backends msgpackc-cxx LABELS unit)
# The backends factory's --tracker spec (the camera on the shipped demo recording; no Kinect here).
reachstim_add_test(NAME tst_tracker_spec SOURCES tst_tracker_spec.cpp LIBRARIES reachstim_backends LABELS sim)
