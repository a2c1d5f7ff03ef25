# RehaStim 1 over ScienceMode 1: the encoder and decoder, and the backend against a fake device on a
# pseudo-terminal (fake_rehastim1, also used by benchmarks/bench_sm1_roundtrip).
add_library(reachstim_fake_rehastim1 STATIC fake_rehastim1.cpp)
target_include_directories(reachstim_fake_rehastim1 PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_fake_rehastim1 PUBLIC reachstim::sciencemode1 reachstim_fake_serial_device)

reachstim_add_test(NAME tst_sm1_protocol SOURCES tst_sm1_protocol.cpp LIBRARIES reachstim::sciencemode1)
reachstim_add_test(NAME tst_rehastim1_stimulator SOURCES tst_rehastim1_stimulator.cpp
                   LIBRARIES reachstim_fake_rehastim1)
reachstim_add_test(NAME tst_sm1_device SOURCES tst_sm1_device.cpp LIBRARIES reachstim::sciencemode1)
