# zmp-robot-sim: the simulated robot on a pseudo-terminal or a TCP port (docs/simulator.md).
# Its command line is the programs' one layer (app/common/CliOptions.h), so all three check and
# name their options alike.
add_executable(zmp-robot-sim
  main.cpp
  RobotSimOptions.cpp RobotSimOptions.h)
target_include_directories(zmp-robot-sim PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(zmp-robot-sim PRIVATE zmp_cli zmp_control zmp_sim zmp_system zmp_version Qt6::Core)
zmp_warnings(zmp-robot-sim)
install(TARGETS zmp-robot-sim RUNTIME DESTINATION bin)
