# The backends factory: the only app/ code that names a backend (devices/sim today, the hardware
# backends next). Both front ends link it; the bedside layer never does.
add_library(reachstim_backends STATIC backend_factory.cpp exoskeleton_spec.cpp stimulator_spec.cpp
                                      device_state.cpp gaze_spec.cpp tracker_spec.cpp)
target_include_directories(reachstim_backends PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_backends PUBLIC reachstim_bedside reachstim::sim reachstim::sciencemode1
                      reachstim::sciencemode2 reachstim::sciencemode4
                      reachstim::pupil PRIVATE reachstim::exoboard reachstim::camera)
