# The executables: the clinician's GUI (reachstim) and the headless engineer's tool (reachstim-cli).
add_subdirectory(task_files)
add_subdirectory(bedside)
add_subdirectory(backends)
add_subdirectory(reports)
add_subdirectory(settings)
add_subdirectory(storage)
add_subdirectory(cli)
add_subdirectory(gui)
