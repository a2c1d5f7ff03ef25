# Persistence: patients, sessions, calibrations and trials in a SQLite file (QSQLITE) or on a PostgreSQL
# server (QPSQL), and the recorder
# thread that drains the tick's queues into it. Qt Core + Sql; what is made of the stored rows (report
# files, PDF reports, progress figures) is app/reports.
add_library(reachstim_storage STATIC
  database_file.cpp
  recorder.cpp
  recording_lock.cpp
  schema.cpp
  server_store.cpp
  session_history.cpp
  store_location.cpp
  sql_helpers.cpp
  sql_patient_rows.cpp
  sql_trial_store.cpp
  trial_record_io.cpp
  trial_rows.cpp
)
target_include_directories(reachstim_storage PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_storage PUBLIC reachstim::trials reachstim::runtime Qt6::Core Qt6::Sql)
