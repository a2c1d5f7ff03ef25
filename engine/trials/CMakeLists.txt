reachstim_engine_library(trials SOURCES trial_statistics.cpp trial_success.cpp lock_metrics.cpp)
