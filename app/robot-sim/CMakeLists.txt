# zmp-robot-sim: the simulated robot on a pseudo-terminal or a TCP port (docs/simulator.md).
# Its command line uses zmpctl's option parser (CliParser), so both tools check and name their
# options alike.
add_executable(zmp-robot-sim
  main.cpp
  RobotSimOptions.cpp RobotSimOptions.h
  ../zmpctl/CliOptions.cpp)
target_include_directories(zmp-robot-sim PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/../zmpctl")
target_link_libraries(zmp-robot-sim PRIVATE zmp_sim zmp_system zmp_version Qt6::Core)
zmp_warnings(zmp-robot-sim)
install(TARGETS zmp-robot-sim RUNTIME DESTINATION bin)
