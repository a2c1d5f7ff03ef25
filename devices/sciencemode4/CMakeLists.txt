# The RehaMove 3 / P24 over ScienceMode 4's mid level (docs/SCIENCEMODE.md section 7). The protocol and the
# frame finder are plain C++; the backend adds the serial port (Qt SerialPort) and its I/O thread.
add_library(reachstim_sciencemode4 STATIC sm4_protocol.cpp sm4_frame_finder.cpp rehamove3_stimulator.cpp)
add_library(reachstim::sciencemode4 ALIAS reachstim_sciencemode4)
target_include_directories(reachstim_sciencemode4 PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_sciencemode4 PUBLIC reachstim::device_interfaces reachstim::common
                      reachstim::stimulation reachstim::sciencemode_framing reachstim::serial Qt6::Core
                      Qt6::SerialPort)
set_target_properties(reachstim_sciencemode4 PROPERTIES AUTOMOC OFF)
