# zmpctl: core from the command line. One file a subcommand; CommandTable.cpp lists them.
add_executable(zmpctl
  main.cpp
  Command.h
  CommandTable.cpp
  CliOptions.cpp CliOptions.h
  InfoCommand.cpp)
target_include_directories(zmpctl PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(zmpctl PRIVATE Qt6::Core zmp_version Eigen3::Eigen LibSVM::LibSVM SQLite::SQLite3 mujoco::mujoco)
zmp_warnings(zmpctl)
install(TARGETS zmpctl RUNTIME DESTINATION bin)
# svr: SVR controller models (core/control).
target_sources(zmpctl PRIVATE SvrCommand.cpp SvrCommand.h SvrInfoCommand.cpp SvrPredictCommand.cpp SvrTrainCommand.cpp)
target_link_libraries(zmpctl PRIVATE zmp_control)
