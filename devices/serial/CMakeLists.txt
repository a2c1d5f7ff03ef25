# What every serial-line device backend shares: opening the port with checked settings, and the FTDI
# latency timer (docs/SCIENCEMODE.md 5.1, 5.6), telling a vanished port, and a wakeable wait on a port (6.5).
add_library(reachstim_serial STATIC serial_settings.cpp serial_latency.cpp port_health.cpp port_waiter.cpp)
add_library(reachstim::serial ALIAS reachstim_serial)
target_include_directories(reachstim_serial PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_serial PUBLIC Qt6::Core Qt6::SerialPort)
set_target_properties(reachstim_serial PROPERTIES AUTOMOC OFF)
