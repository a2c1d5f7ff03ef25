# What every serial-line device backend shares: opening the port with checked settings, and the FTDI
# latency timer (docs/SCIENCEMODE.md 5.1, 5.6), telling a vanished port, a wakeable wait on a port (6.5), and
# the I/O thread with its hand-off (io_thread, reply_mailbox.h).
add_library(reachstim_serial STATIC serial_settings.cpp serial_latency.cpp port_health.cpp port_waiter.cpp
            io_thread.cpp)
add_library(reachstim::serial ALIAS reachstim_serial)
target_include_directories(reachstim_serial PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_serial PUBLIC Qt6::Core Qt6::SerialPort)
set_target_properties(reachstim_serial PROPERTIES AUTOMOC OFF)

# A raw pseudo-terminal pair, the line of a device that is a program (the emulator, the tests' fake
# devices). Plain POSIX: no Qt, so the emulator stays Qt-free.
add_library(reachstim_pseudo_terminal STATIC pseudo_terminal.cpp)
add_library(reachstim::pseudo_terminal ALIAS reachstim_pseudo_terminal)
target_include_directories(reachstim_pseudo_terminal PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_pseudo_terminal PUBLIC reachstim::common PRIVATE util)
set_target_properties(reachstim_pseudo_terminal PROPERTIES AUTOMOC OFF)
