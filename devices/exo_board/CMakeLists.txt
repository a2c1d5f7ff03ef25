# The exoskeleton's microcontroller board (docs/EXOBOARD_PROTOCOL.md). The protocol and the board side
# are Qt-free (the emulator and the firmware can reuse them); the host side runs on QSerialPort.
find_package(Threads REQUIRED)

add_library(reachstim_exoboard_core STATIC exoboard_protocol.cpp exoboard_board.cpp)
add_library(reachstim::exoboard_core ALIAS reachstim_exoboard_core)
target_include_directories(reachstim_exoboard_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_exoboard_core PUBLIC reachstim::device_interfaces Threads::Threads)
set_target_properties(reachstim_exoboard_core PROPERTIES AUTOMOC OFF)  # no Qt

add_library(reachstim_exoboard STATIC exoboard_host.cpp)
add_library(reachstim::exoboard ALIAS reachstim_exoboard)
target_link_libraries(reachstim_exoboard PUBLIC reachstim::exoboard_core reachstim::serial Qt6::Core Qt6::SerialPort)
