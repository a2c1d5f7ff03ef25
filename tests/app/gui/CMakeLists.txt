reachstim_add_test(NAME tst_main_window SOURCES tst_main_window.cpp LIBRARIES reachstim_gui_lib reachstim_backends LABELS gui)
reachstim_add_test(NAME tst_app_settings SOURCES tst_app_settings.cpp LIBRARIES reachstim::settings LABELS unit)
reachstim_add_test(NAME tst_bedside_controller SOURCES tst_bedside_controller.cpp LIBRARIES reachstim_gui_lib reachstim_backends
                   LABELS sim)
reachstim_add_test(NAME tst_setup_wizard SOURCES tst_setup_wizard.cpp LIBRARIES reachstim_gui_lib reachstim_backends LABELS gui sim)
reachstim_add_test(NAME tst_gui_trial SOURCES tst_gui_trial.cpp LIBRARIES reachstim_gui_lib reachstim_backends LABELS gui sim)
reachstim_add_test(NAME tst_device_status SOURCES tst_device_status.cpp LIBRARIES reachstim_gui_lib LABELS unit)
reachstim_add_test(NAME tst_camera_feed SOURCES tst_camera_feed.cpp LIBRARIES reachstim_gui_lib LABELS gui)
reachstim_add_test(NAME tst_gui_recording SOURCES tst_gui_recording.cpp LIBRARIES reachstim_scripted_therapist reachstim_backends
                   LABELS gui sim TIMEOUT 300)
reachstim_add_test(NAME tst_gaze_tasks SOURCES tst_gaze_tasks.cpp LIBRARIES reachstim_gui_lib reachstim_backends LABELS gui sim)
reachstim_add_test(NAME tst_placement_brakes SOURCES tst_placement_brakes.cpp LIBRARIES reachstim_gui_lib reachstim_backends LABELS gui sim)
# The GUI on the RehaStim 1 and exoskeleton board backends over pseudo-terminals: ports shown, a pulled
# device shown lost in the safe state; a device that cannot be opened ends `reachstim` with the reason.
reachstim_add_test(NAME tst_device_lost SOURCES tst_device_lost.cpp
                   LIBRARIES reachstim_gui_lib reachstim_backends reachstim_fake_rehastim1 reachstim::exoboard reachstim_board_on_pty
                   LABELS gui)
add_dependencies(tst_device_lost reachstim)
# The gaze screen fed by Pupil Core (the fake Pupil); the tracker lost mid-selection.
reachstim_add_test(NAME tst_gaze_tracker SOURCES tst_gaze_tracker.cpp LIBRARIES reachstim_gui_lib reachstim_backends
                   msgpackc-cxx LABELS gui)
reachstim_add_test(NAME tst_fault_drill_menu SOURCES tst_fault_drill_menu.cpp LIBRARIES reachstim_gui_lib reachstim_backends LABELS gui sim)
