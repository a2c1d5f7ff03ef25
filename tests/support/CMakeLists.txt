# What several tests and benchmarks share to stand in for a device on a pseudo-terminal.
# The exoskeleton board's side on a pty, for the tests and benchmarks that open the board host.
add_library(reachstim_board_on_pty STATIC board_on_pty.cpp)
target_include_directories(reachstim_board_on_pty PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_board_on_pty PUBLIC reachstim::exoboard_core reachstim::pseudo_terminal)
set_target_properties(reachstim_board_on_pty PROPERTIES AUTOMOC OFF)

# The serving loop of the tests' fake ScienceMode devices (tests/devices/sciencemode*/fake_*).
add_library(reachstim_fake_serial_device STATIC fake_serial_device.cpp)
target_include_directories(reachstim_fake_serial_device PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_fake_serial_device PUBLIC reachstim::pseudo_terminal)
set_target_properties(reachstim_fake_serial_device PROPERTIES AUTOMOC OFF)
