# The German and Italian translations: complete, in step with the sources (runs lupdate), embedded and
# chosen by app/gui/language.h; the task texts list covers resources/tasks/*.json.
reachstim_add_test(NAME tst_translations SOURCES tst_translations.cpp LIBRARIES reachstim_gui_lib LABELS unit
                   TIMEOUT 180)
