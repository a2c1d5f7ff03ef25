# Report files: the CSV tables and JSON of a trial or a session (from a run or from the database), the
# study tables, the progress figures over sessions and the content of the PDF reports. Qt Core (and the
# storage library's Qt Sql), so the headless tool can write them.
add_library(reachstim_reports STATIC
  csv_writer.cpp
  patient_progress.cpp
  progress_report.cpp
  session_export.cpp
  session_report.cpp
  study_outcome_tables.cpp
  study_tables.cpp
  task_success_text.cpp
  trial_export.cpp
  trial_files.cpp
  trial_summary.cpp
)
target_include_directories(reachstim_reports PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_reports PUBLIC reachstim::trials reachstim_storage reachstim_bedside_files Qt6::Core)

# The PDF reports need Qt Gui (QPdfWriter, fonts): their own small library, so the one above (and the
# headless runs that link it) stay free of Qt Gui.
add_library(reachstim_reports_pdf STATIC session_report_pdf.cpp report_plot_painter.cpp)
target_link_libraries(reachstim_reports_pdf PUBLIC reachstim_reports Qt6::Gui)
