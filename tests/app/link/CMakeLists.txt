# The module link (app/link, docs/MODULE_LINK.md).
reachstim_add_test(NAME tst_link_datagram SOURCES tst_link_datagram.cpp LIBRARIES reachstim_link_codec LABELS unit)

# The listener against a trial: every kind of bad datagram dropped and counted, status answered, the
# emergency stop acted on within one tick (reachstim-cli trial --link on the virtual patient).
reachstim_add_test(NAME tst_cli_trial_link SOURCES tst_cli_trial_link.cpp LIBRARIES reachstim_link_codec Qt6::Network
                   LABELS sim TIMEOUT 120)
add_dependencies(tst_cli_trial_link reachstim-cli)
