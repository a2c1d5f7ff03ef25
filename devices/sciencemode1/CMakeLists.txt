# The RehaStim 1 over ScienceMode 1 (docs/SCIENCEMODE.md section 5). The protocol unit is plain C++; the
# backend adds the serial port (Qt SerialPort) and its I/O thread.
add_library(reachstim_sciencemode1 STATIC sm1_protocol.cpp rehastim1_stimulator.cpp)
add_library(reachstim::sciencemode1 ALIAS reachstim_sciencemode1)
target_include_directories(reachstim_sciencemode1 PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_sciencemode1 PUBLIC reachstim::device_interfaces reachstim::common
                      reachstim::stimulation reachstim::serial Qt6::Core Qt6::SerialPort)
set_target_properties(reachstim_sciencemode1 PROPERTIES AUTOMOC OFF)
# The device side (docs/SCIENCEMODE.md 5.8): plain C++ as well, run by the emulator and the backend's test fake.
target_sources(reachstim_sciencemode1 PRIVATE sm1_device.cpp)
