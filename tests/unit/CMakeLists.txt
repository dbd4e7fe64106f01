# Unit tests: one suite per core folder, no processes, no devices.
zmp_add_test(tst_sample_ring SOURCES tst_SampleRing.cpp LABEL unit LIBS zmp_loop)
zmp_add_test(tst_loop_state_machine SOURCES tst_LoopStateMachine.cpp LABEL unit LIBS zmp_loop)
zmp_add_test(tst_parameters SOURCES tst_Parameters.cpp LABEL unit LIBS zmp_loop)
zmp_add_test(tst_robot_description SOURCES tst_RobotDescription.cpp LABEL unit
  LIBS zmp_robot nlohmann_json::nlohmann_json)
zmp_add_test(tst_link_codec SOURCES tst_LinkCodec.cpp LABEL unit LIBS zmp_link_codec)
zmp_add_test(tst_sim_robot SOURCES tst_SimulatedRobot.cpp LABEL unit LIBS zmp_sim)
zmp_add_test(tst_sim_sensor_model SOURCES tst_SimSensorModel.cpp LABEL unit LIBS zmp_sim)
zmp_add_test(tst_sim_endpoint SOURCES tst_SimEndpoint.cpp LABEL unit LIBS zmp_sim)
zmp_add_test(tst_sim_disturbance SOURCES tst_SimDisturbance.cpp LABEL unit LIBS zmp_sim)
