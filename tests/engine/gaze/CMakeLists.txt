reachstim_add_test(NAME tst_fixation_detector SOURCES tst_fixation_detector.cpp
                   LIBRARIES reachstim::gaze LABELS unit)
reachstim_add_test(NAME tst_gaze_selection SOURCES tst_gaze_selection.cpp
                   LIBRARIES reachstim::gaze LABELS unit)
