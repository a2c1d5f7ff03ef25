reachstim_add_test(NAME tst_cli_trial SOURCES tst_cli_trial.cpp LABELS sim TIMEOUT 300)
add_dependencies(tst_cli_trial reachstim-cli)

# The same files under a German C locale (decimal comma): generates de_DE.UTF-8 as root when missing.
reachstim_add_test(NAME tst_cli_trial_locale SOURCES tst_cli_trial_locale.cpp LABELS sim TIMEOUT 300)
add_dependencies(tst_cli_trial_locale reachstim-cli)

# The study's cohort loop in-process: a subject who cannot be set up is reported, not dropped.
reachstim_add_test(NAME tst_study_runner SOURCES tst_study_runner.cpp LIBRARIES reachstim_trial_lib LABELS sim)

# reachstim-cli study --cohort random and trial --subject random:SEED as other programs use them.
reachstim_add_test(NAME tst_cli_study SOURCES tst_cli_study.cpp LABELS sim TIMEOUT 300)
add_dependencies(tst_cli_study reachstim-cli)

# The fault matrix: every --fault kind at three moments of a trial, checked from the written files.
reachstim_add_test(NAME tst_cli_faults SOURCES tst_cli_faults.cpp LABELS sim TIMEOUT 300)
add_dependencies(tst_cli_faults reachstim-cli)

# Sessions of one patient vary as a person does (electrodes, the day's fatigue, training).
reachstim_add_test(NAME tst_cli_sessions SOURCES tst_cli_sessions.cpp LABELS sim TIMEOUT 300)
add_dependencies(tst_cli_sessions reachstim-cli)

# A short study (S1-S5, one trial, both --controller values) bounded by the README's results.
reachstim_add_test(NAME tst_cli_study_short SOURCES tst_cli_study_short.cpp LABELS sim TIMEOUT 120)
add_dependencies(tst_cli_study_short reachstim-cli)

# The task success and the joints at their brakes (issue 14), recomputed from the study's files.
reachstim_add_test(NAME tst_cli_study_outcomes SOURCES tst_cli_study_outcomes.cpp LIBRARIES reachstim::trials
                   LABELS sim TIMEOUT 120)
add_dependencies(tst_cli_study_outcomes reachstim-cli)

# The tracker's final correction on one S1 trial, with and without it (issue 14).
reachstim_add_test(NAME tst_cli_tracker_correction SOURCES tst_cli_tracker_correction.cpp LABELS sim TIMEOUT 60)
add_dependencies(tst_cli_tracker_correction reachstim-cli)
