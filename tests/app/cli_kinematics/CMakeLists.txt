reachstim_add_test(NAME tst_cli_kinematics SOURCES tst_cli_kinematics.cpp
                   LIBRARIES Qt6::Core Eigen3::Eigen LABELS unit)
add_dependencies(tst_cli_kinematics reachstim-cli)
