# The RehaStim 2 over ScienceMode 2 (docs/SCIENCEMODE.md section 6). The protocol unit is plain C++; the
# backend adds the serial port (Qt SerialPort) and its I/O thread.
add_library(reachstim_sciencemode2_protocol STATIC sm2_protocol.cpp)
add_library(reachstim::sciencemode2_protocol ALIAS reachstim_sciencemode2_protocol)
target_include_directories(reachstim_sciencemode2_protocol PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_sciencemode2_protocol PUBLIC reachstim::common reachstim::stimulation
                      reachstim::sciencemode_framing)
set_target_properties(reachstim_sciencemode2_protocol PROPERTIES AUTOMOC OFF)

add_library(reachstim_sciencemode2 STATIC rehastim2_stimulator.cpp)
add_library(reachstim::sciencemode2 ALIAS reachstim_sciencemode2)
target_include_directories(reachstim_sciencemode2 PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_sciencemode2 PUBLIC reachstim::sciencemode2_protocol reachstim::device_interfaces
                      reachstim::serial Qt6::Core Qt6::SerialPort)
set_target_properties(reachstim_sciencemode2 PROPERTIES AUTOMOC OFF)
