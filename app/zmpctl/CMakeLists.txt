# zmpctl: core from the command line. One file a subcommand; CommandTable.cpp lists them.
add_executable(zmpctl
  main.cpp
  Command.h
  CommandTable.cpp
  CliOptions.cpp CliOptions.h
  InfoCommand.cpp
  SessionCommand.cpp)
target_include_directories(zmpctl PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(zmpctl PRIVATE Qt6::Core zmp_version Eigen3::Eigen LibSVM::LibSVM SQLite::SQLite3 mujoco::mujoco)
target_link_libraries(zmpctl PRIVATE zmp_session)
zmp_warnings(zmpctl)
install(TARGETS zmpctl RUNTIME DESTINATION bin)
