# What both executables wire the same way: where the robot is, the default SVR model, the
# termination signals.
zmp_add_library(zmp_app_common
  SOURCES
    ConnectionTarget.cpp ConnectionTarget.h
    DefaultSvr.cpp DefaultSvr.h
    TerminationSignals.cpp TerminationSignals.h
  PUBLIC_LIBS zmp_link zmp_sim_transport zmp_robot zmp_control zmp_session Qt6::Core)
target_include_directories(zmp_app_common PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(zmp_app_common PRIVATE ZMP_SOURCE_RESOURCES="${PROJECT_SOURCE_DIR}/resources")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/resources/control" DESTINATION share/zmp-console
  OPTIONAL FILES_MATCHING PATTERN "default-svr.model*")
