# Unit tests: one suite per core folder, no processes, no devices.
zmp_add_test(tst_performance_metrics SOURCES tst_PerformanceMetrics.cpp LABEL unit LIBS zmp_session)
zmp_add_test(tst_session_file SOURCES tst_SessionFile.cpp tst_SessionTestData.h LABEL unit
  LIBS zmp_session zmp_version SQLite::SQLite3)
