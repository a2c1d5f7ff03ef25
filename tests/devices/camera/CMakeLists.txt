# The colour-marker camera: tracking on rendered frames, replay folders, the tracker's thread, the Kinect
# without a device.
reachstim_add_test(NAME tst_marker_tracking SOURCES tst_marker_tracking.cpp LIBRARIES reachstim_marker_scene)
reachstim_add_test(NAME tst_replay_folder SOURCES tst_replay_folder.cpp LIBRARIES reachstim_marker_scene)
reachstim_add_test(NAME tst_camera_tracker SOURCES tst_camera_tracker.cpp LIBRARIES reachstim_marker_scene)
