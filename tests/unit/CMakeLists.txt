# Unit tests: one suite per core folder, no processes, no devices.
zmp_add_test(tst_sample_ring SOURCES tst_SampleRing.cpp LABEL unit LIBS zmp_loop)
zmp_add_test(tst_loop_state_machine SOURCES tst_LoopStateMachine.cpp LABEL unit LIBS zmp_loop)
zmp_add_test(tst_parameters SOURCES tst_Parameters.cpp LABEL unit LIBS zmp_loop)
zmp_add_test(tst_robot_description SOURCES tst_RobotDescription.cpp LABEL unit
  LIBS zmp_robot nlohmann_json::nlohmann_json)
zmp_add_test(tst_link_codec SOURCES tst_LinkCodec.cpp LABEL unit LIBS zmp_link_codec)
zmp_add_test(tst_robot_kinematics SOURCES tst_Kinematics.cpp LABEL unit LIBS zmp_robot)
zmp_add_test(tst_robot_cop SOURCES tst_CenterOfPressure.cpp LABEL unit LIBS zmp_robot)
zmp_add_test(tst_signal_butterworth SOURCES tst_Butterworth.cpp LABEL unit LIBS zmp_signal)
zmp_add_test(tst_gait_reference SOURCES tst_GaitReference.cpp tst_ReferenceOracle.h LABEL unit
  LIBS zmp_gait Eigen3::Eigen)
zmp_add_test(tst_gait_clock SOURCES tst_GaitClock.cpp LABEL unit LIBS zmp_gait)
zmp_add_test(tst_gait_parameters SOURCES tst_GaitParameters.cpp LABEL unit LIBS zmp_gait)
zmp_add_test(tst_estimation SOURCES tst_Estimation.cpp tst_ReferenceOracle.h LABEL unit
  LIBS zmp_estimation Eigen3::Eigen)
zmp_add_test(tst_link_statistics SOURCES tst_LinkStatistics.cpp LABEL unit LIBS zmp_link)
zmp_add_test(tst_link_in_process SOURCES tst_LinkInProcess.cpp tst_LinkRobotSide.h LABEL unit LIBS zmp_link)
zmp_add_test(tst_walking_gait SOURCES tst_WalkingGait.cpp LABEL unit LIBS zmp_gait zmp_robot)
zmp_add_test(tst_svr_model SOURCES tst_SvrModel.cpp LABEL unit LIBS zmp_control LibSVM::LibSVM)
zmp_add_test(tst_svr_model_reader SOURCES tst_SvrModelReader.cpp LABEL unit LIBS zmp_control)
zmp_add_test(tst_svr_scaling SOURCES tst_SvrScaling.cpp LABEL unit LIBS zmp_control)
zmp_add_test(tst_pd_controller SOURCES tst_PdController.cpp LABEL unit LIBS zmp_control)
zmp_add_test(tst_control_output_stage SOURCES tst_ControlOutputStage.cpp LABEL unit LIBS zmp_control)
zmp_add_test(tst_control_inputs SOURCES tst_ControlInputs.cpp LABEL unit LIBS zmp_control)
zmp_add_test(tst_control_vector_exp SOURCES tst_ControlVectorExp.cpp LABEL unit LIBS zmp_control)
zmp_add_test(tst_svr_trainer SOURCES tst_SvrTrainer.cpp LABEL unit LIBS zmp_control LibSVM::LibSVM)
zmp_add_test(tst_robot_sensing_period SOURCES tst_RobotSensingPeriod.cpp LABEL unit
  LIBS zmp_robot zmp_signal)
zmp_add_test(tst_performance_metrics SOURCES tst_PerformanceMetrics.cpp LABEL unit LIBS zmp_session)
zmp_add_test(tst_session_file SOURCES tst_SessionFile.cpp tst_SessionTestData.h LABEL unit
  LIBS zmp_session zmp_version SQLite::SQLite3)
