# Report files (CSV now; PDF later). Qt Core only, so the headless tool can write them.
add_library(reachstim_reports STATIC
  csv_writer.cpp
  trial_files.cpp
  trial_summary.cpp
  study_tables.cpp
)
target_include_directories(reachstim_reports PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_reports PUBLIC reachstim::trials Qt6::Core)
