# RehaMove 3 over ScienceMode 4: the protocol against the notes' test vectors, the frame finder, and the
# backend against a fake device on a pseudo-terminal (fake_rehamove3).
reachstim_add_test(NAME tst_sm4_protocol SOURCES tst_sm4_protocol.cpp LIBRARIES reachstim::sciencemode4)
reachstim_add_test(NAME tst_sm4_frame_finder SOURCES tst_sm4_frame_finder.cpp LIBRARIES reachstim::sciencemode4)
add_library(reachstim_fake_rehamove3 STATIC fake_rehamove3.cpp)
target_include_directories(reachstim_fake_rehamove3 PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_fake_rehamove3 PUBLIC reachstim::sciencemode4 reachstim_fake_serial_device)
reachstim_add_test(NAME tst_rehamove3_stimulator SOURCES tst_rehamove3_stimulator.cpp
                   LIBRARIES reachstim_fake_rehamove3)
