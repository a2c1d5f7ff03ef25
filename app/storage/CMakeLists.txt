# Persistence: patients, sessions, calibrations and trials in one SQLite file (QSQLITE), the recorder
# thread that drains the tick's queues into it, and the export of a stored trial as report files.
add_library(reachstim_storage STATIC
  database_file.cpp
  patient_progress.cpp
  progress_report.cpp
  recorder.cpp
  recording_lock.cpp
  schema.cpp
  session_export.cpp
  session_report.cpp
  sql_helpers.cpp
  sqlite_patient_rows.cpp
  sqlite_trial_store.cpp
  trial_export.cpp
  trial_record_io.cpp
  trial_rows.cpp
)
target_include_directories(reachstim_storage PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_storage PUBLIC reachstim::trials reachstim::runtime reachstim_reports
                      Qt6::Core Qt6::Sql)

# The PDF session report needs Qt Gui (QPdfWriter, fonts): its own small library, so the storage library
# and the headless tool stay Qt Core + Sql.
add_library(reachstim_storage_pdf STATIC session_report_pdf.cpp report_plot_painter.cpp)
target_link_libraries(reachstim_storage_pdf PUBLIC reachstim_storage Qt6::Gui)
