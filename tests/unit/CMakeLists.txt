# Unit tests: one suite per core folder, no processes, no devices.
zmp_add_test(tst_robot_description SOURCES tst_RobotDescription.cpp LABEL unit
  LIBS zmp_robot nlohmann_json::nlohmann_json)
