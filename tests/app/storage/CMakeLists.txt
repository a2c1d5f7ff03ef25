reachstim_add_test(NAME tst_storage_schema SOURCES tst_storage_schema.cpp LIBRARIES reachstim_storage LABELS unit)
add_dependencies(tst_storage_schema reachstim-cli)
reachstim_add_test(NAME tst_storage_round_trip SOURCES tst_storage_round_trip.cpp LIBRARIES reachstim_storage
                   LABELS unit)
reachstim_add_test(NAME tst_storage_bad_files SOURCES tst_storage_bad_files.cpp LIBRARIES reachstim_storage
                   LABELS unit)
reachstim_add_test(NAME tst_store_location SOURCES tst_store_location.cpp LIBRARIES reachstim_storage
                   LABELS unit)
reachstim_add_test(NAME tst_recorder SOURCES tst_recorder.cpp LIBRARIES reachstim_storage LABELS unit)

# The SIGKILL test runs a helper that records until it is killed.
add_executable(storage_crash_helper storage_crash_helper.cpp)
target_link_libraries(storage_crash_helper PRIVATE reachstim_storage)
reachstim_add_test(NAME tst_storage_crash SOURCES tst_storage_crash.cpp LIBRARIES reachstim_storage
                   LABELS slow)
add_dependencies(tst_storage_crash storage_crash_helper)
reachstim_add_test(NAME tst_storage_cli SOURCES tst_storage_cli.cpp LIBRARIES reachstim_storage reachstim_reports
                   LABELS unit)
add_dependencies(tst_storage_cli reachstim-cli)
reachstim_add_test(NAME tst_data_folder SOURCES tst_data_folder.cpp LIBRARIES reachstim_storage LABELS unit)

# A real PostgreSQL server started by the test (tests/support/postgres_server.h; Debian postgresql).
reachstim_add_test(NAME tst_storage_postgres SOURCES tst_storage_postgres.cpp
                   LIBRARIES reachstim_storage reachstim_reports LABELS slow)
add_dependencies(tst_storage_postgres storage_crash_helper reachstim-cli)
