# The real-time runner, the virtual-clock runner, SPSC queues, the command mailbox, timing statistics.
find_package(Threads REQUIRED)
reachstim_engine_library(runtime
  SOURCES fast_runner.cpp realtime_runner.cpp timing_stats.cpp virtual_clock_runner.cpp
  DEPENDS reachstim::safety Threads::Threads)
