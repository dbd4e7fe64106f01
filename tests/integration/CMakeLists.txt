# Integration tests: real executables, real pseudo-terminals, the real simulator.
zmp_add_test(tst_zmpctl_cli SOURCES tst_ZmpctlCli.cpp LABEL integration LIBS zmp_version)
target_compile_definitions(tst_zmpctl_cli PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>")
add_dependencies(tst_zmpctl_cli zmpctl)
zmp_add_test(tst_sim_robot_process SOURCES tst_SimRobotProcess.cpp LABEL integration LIBS zmp_robot zmp_link_codec mujoco::mujoco Qt6::SerialPort Qt6::Network)
target_compile_definitions(tst_sim_robot_process PRIVATE ZMP_ROBOT_SIM_PATH="$<TARGET_FILE:zmp-robot-sim>")
add_dependencies(tst_sim_robot_process zmp-robot-sim)
