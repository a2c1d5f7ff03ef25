# Benchmarks are their own executables that print measured figures. They are built with the project
# but never registered with CTest: timing belongs here, not in unit tests. One line per benchmark:
#   add_executable(bench_<what> bench_<what>.cpp) + target_link_libraries(...)
add_executable(bench_realtime_latency bench_realtime_latency.cpp)
target_link_libraries(bench_realtime_latency PRIVATE reachstim::runtime)
add_executable(bench_virtual_patient bench_virtual_patient.cpp)
target_link_libraries(bench_virtual_patient PRIVATE reachstim::sim reachstim::motion reachstim::identification)
add_executable(bench_monitor_replot bench_monitor_replot.cpp)
target_link_libraries(bench_monitor_replot PRIVATE reachstim::widgets Qt6::Test)
add_executable(bench_headless_trial bench_headless_trial.cpp)
target_link_libraries(bench_headless_trial PRIVATE reachstim_app_session reachstim::tasks_io)
add_executable(bench_recorder bench_recorder.cpp)
target_link_libraries(bench_recorder PRIVATE reachstim_storage)
