# Demonstration and documentation helpers, never part of the clinical application: built with the tests
# (REACHSTIM_BUILD_TESTS), which CI turns on.

# A scripted therapist that presses the wizard's real buttons (tests, benchmarks, screenshots).
add_library(reachstim_scripted_therapist STATIC scripted_therapist/scripted_therapist.cpp)
target_include_directories(reachstim_scripted_therapist PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_scripted_therapist PUBLIC reachstim_gui_lib)

# PNGs of every screen for the README (docs/screenshots/), with the scripted therapist on the virtual patient.
qt_add_executable(reachstim-screenshots screenshots/screenshots_main.cpp)
target_link_libraries(reachstim-screenshots PRIVATE reachstim_scripted_therapist reachstim_backends
                      reachstim_trial_lib)

# The arm-drop probe: set-up and trial on the virtual patient stopped at a chosen moment, then 2 s watched
# (docs/SAFETY.md "The arm never falls"; tests/app/bedside/tst_arm_never_falls, benchmarks/bench_arm_drop).
add_library(reachstim_arm_drop_probe STATIC arm_drop/arm_drop_probe.cpp)
target_include_directories(reachstim_arm_drop_probe PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_arm_drop_probe PUBLIC reachstim_backends)

# Synthetic RGB-D frames of marker balls with known centres: the camera tracker's tests, its benchmark
# and the shipped recording resources/camera/demo_replay (reachstim-marker-scene DIR).
add_library(reachstim_marker_scene STATIC marker_scene/marker_scene.cpp)
target_include_directories(reachstim_marker_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_marker_scene PUBLIC reachstim::camera)
add_executable(reachstim-marker-scene marker_scene/marker_scene_main.cpp)
target_link_libraries(reachstim-marker-scene PRIVATE reachstim_marker_scene)
