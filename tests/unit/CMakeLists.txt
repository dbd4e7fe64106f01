# Unit tests: one suite per core folder, no processes, no devices.
zmp_add_test(tst_svr_model SOURCES tst_SvrModel.cpp LABEL unit LIBS zmp_control LibSVM::LibSVM)
zmp_add_test(tst_svr_model_reader SOURCES tst_SvrModelReader.cpp LABEL unit LIBS zmp_control)
zmp_add_test(tst_svr_scaling SOURCES tst_SvrScaling.cpp LABEL unit LIBS zmp_control)
zmp_add_test(tst_pd_controller SOURCES tst_PdController.cpp LABEL unit LIBS zmp_control)
zmp_add_test(tst_control_output_stage SOURCES tst_ControlOutputStage.cpp LABEL unit LIBS zmp_control)
zmp_add_test(tst_control_inputs SOURCES tst_ControlInputs.cpp LABEL unit LIBS zmp_control)
zmp_add_test(tst_control_simd_kernels SOURCES tst_ControlSimdKernels.cpp LABEL unit LIBS zmp_control)
zmp_add_test(tst_svr_trainer SOURCES tst_SvrTrainer.cpp LABEL unit LIBS zmp_control LibSVM::LibSVM)
