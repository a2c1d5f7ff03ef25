# reachstim_tasks_io: task files (JSON) -> engine TaskDefinitions. Qt Core only.
# The shipped tasks in resources/tasks/ are compiled in as Qt resources (:/reachstim/tasks/<name>.json),
# so an installed program needs no resource folder; loadTask() lets edited copies on disk override them.
add_library(reachstim_tasks_io STATIC
  task_file.cpp
  task_library.cpp
)
add_library(reachstim::tasks_io ALIAS reachstim_tasks_io)
target_include_directories(reachstim_tasks_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_tasks_io PUBLIC reachstim::tasks Qt6::Core)

file(GLOB task_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/tasks/*.json)
qt_add_resources(reachstim_tasks_io reachstim_task_files
  PREFIX /reachstim
  BASE ${PROJECT_SOURCE_DIR}/resources
  FILES ${task_files}
)
