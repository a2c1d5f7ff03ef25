reachstim_add_test(NAME tst_simulated_trial SOURCES tst_simulated_trial.cpp
                   LIBRARIES reachstim_app_session reachstim::tasks_io LABELS sim)
