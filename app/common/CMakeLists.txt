# What both executables wire the same way: where the robot is.
zmp_add_library(zmp_app_common
  SOURCES ConnectionTarget.cpp ConnectionTarget.h
  PUBLIC_LIBS zmp_link zmp_sim_transport zmp_robot)
target_include_directories(zmp_app_common PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
