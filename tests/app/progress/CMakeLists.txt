# Progress over sessions (app/reports/patient_progress) and the PDF commands of reachstim-cli (report,
# progress), which the tests run as the engineers do and check with poppler-utils (pdfinfo, pdftoppm).
reachstim_add_test(NAME tst_progress SOURCES tst_progress.cpp LIBRARIES reachstim_reports Qt6::Gui LABELS unit)
add_dependencies(tst_progress reachstim-cli)
# The GUI panel over the same data (app/gui/progress_panel); here beside its data set rather than in
# tests/app/gui, whose set-up is about the live session.
reachstim_add_test(NAME tst_progress_panel SOURCES tst_progress_panel.cpp LIBRARIES reachstim_gui_lib LABELS gui)
