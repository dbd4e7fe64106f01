# Unit tests: one suite per core folder, no processes, no devices.
zmp_add_test(tst_robot_description SOURCES tst_RobotDescription.cpp LABEL unit
  LIBS zmp_robot nlohmann_json::nlohmann_json)
zmp_add_test(tst_robot_kinematics SOURCES tst_Kinematics.cpp LABEL unit LIBS zmp_robot)
zmp_add_test(tst_robot_cop SOURCES tst_CenterOfPressure.cpp LABEL unit LIBS zmp_robot)
zmp_add_test(tst_signal_butterworth SOURCES tst_Butterworth.cpp LABEL unit LIBS zmp_signal)
zmp_add_test(tst_robot_sensing_period SOURCES tst_RobotSensingPeriod.cpp LABEL unit
  LIBS zmp_robot zmp_signal)
