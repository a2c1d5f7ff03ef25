reachstim_add_test(NAME tst_spsc_queue SOURCES tst_spsc_queue.cpp LIBRARIES reachstim::runtime LABELS unit)
reachstim_add_test(NAME tst_command_mailbox SOURCES tst_command_mailbox.cpp LIBRARIES reachstim::runtime LABELS unit)
reachstim_add_test(NAME tst_timing_stats SOURCES tst_timing_stats.cpp LIBRARIES reachstim::runtime LABELS unit)
reachstim_add_test(NAME tst_realtime_runner SOURCES tst_realtime_runner.cpp LIBRARIES reachstim::runtime LABELS unit)
reachstim_add_test(NAME tst_virtual_clock_runner SOURCES tst_virtual_clock_runner.cpp LIBRARIES reachstim::runtime LABELS unit)
# Replaces the global operator new/delete, so it is an executable of its own.
reachstim_add_test(NAME tst_runner_allocations SOURCES tst_runner_allocations.cpp LIBRARIES reachstim::runtime LABELS unit)
reachstim_add_test(NAME tst_latest_value SOURCES tst_latest_value.cpp LIBRARIES reachstim::runtime LABELS unit)
