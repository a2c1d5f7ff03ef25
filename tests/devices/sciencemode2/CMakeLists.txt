# RehaStim 2 over ScienceMode 2: the protocol against the notes' test vectors and the frame finder, and
# the backend against a fake device on a pseudo-terminal (fake_rehastim2).
add_library(reachstim_fake_rehastim2 STATIC fake_rehastim2.cpp)
target_include_directories(reachstim_fake_rehastim2 PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_fake_rehastim2 PUBLIC reachstim::sciencemode2 reachstim_fake_serial_device)

reachstim_add_test(NAME tst_sm2_protocol SOURCES tst_sm2_protocol.cpp LIBRARIES reachstim::sciencemode2_protocol)
reachstim_add_test(NAME tst_rehastim2_stimulator SOURCES tst_rehastim2_stimulator.cpp
                   LIBRARIES reachstim_fake_rehastim2)
