# Unit tests: one suite per core folder, no processes, no devices.
zmp_add_test(tst_gait_reference SOURCES tst_GaitReference.cpp tst_ReferenceOracle.h LABEL unit
  LIBS zmp_gait Eigen3::Eigen)
zmp_add_test(tst_gait_clock SOURCES tst_GaitClock.cpp LABEL unit LIBS zmp_gait)
zmp_add_test(tst_gait_parameters SOURCES tst_GaitParameters.cpp LABEL unit LIBS zmp_gait)
zmp_add_test(tst_estimation SOURCES tst_Estimation.cpp tst_ReferenceOracle.h LABEL unit
  LIBS zmp_estimation Eigen3::Eigen)
