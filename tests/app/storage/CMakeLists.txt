reachstim_add_test(NAME tst_storage_schema SOURCES tst_storage_schema.cpp LIBRARIES reachstim_storage LABELS unit)
reachstim_add_test(NAME tst_storage_round_trip SOURCES tst_storage_round_trip.cpp LIBRARIES reachstim_storage
                   LABELS unit)
reachstim_add_test(NAME tst_storage_bad_files SOURCES tst_storage_bad_files.cpp LIBRARIES reachstim_storage
                   LABELS unit)
