# The safety supervisor and the emergency-stop flag. supervisor.h uses TickContext from
# engine/runtime/tick_handler.h, a header-only struct, so this library links nothing of runtime.
reachstim_engine_library(safety SOURCES supervisor.cpp)
