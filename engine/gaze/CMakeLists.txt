# Gaze selection (Klauer et al. 2014, section 2.1): I-DT fixation detection with the user's spatial and
# temporal thresholds, and the eye-tracker screen's selection state machine. Pure logic, no Qt.
reachstim_engine_library(gaze
  SOURCES
    fixation_detector.cpp
    gaze_layout.cpp
    gaze_selection.cpp
)
