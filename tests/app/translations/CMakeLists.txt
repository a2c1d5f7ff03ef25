# The German and Italian translations: complete, in step with the sources (runs lupdate), embedded and
# chosen by app/i18n/language.h; the task texts list covers resources/tasks/*.json; both executables'
# --help, the task list, the stop sources and the screens' numbers follow the language.
reachstim_add_test(NAME tst_translations SOURCES tst_translations.cpp LIBRARIES reachstim_gui_lib LABELS unit
                   TIMEOUT 180)
add_dependencies(tst_translations reachstim reachstim-cli)
