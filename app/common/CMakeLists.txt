# The command-line layer of the three programs (zmpctl, zmp-console, zmp-robot-sim): options,
# exit codes, standard streams. Qt Core alone, so the simulator links it without the link.
zmp_add_library(zmp_cli
  SOURCES
    CliOptions.cpp CliOptions.h
    StandardStreams.cpp StandardStreams.h
    KeyOption.cpp KeyOption.h
    StopSignals.cpp StopSignals.h
  PUBLIC_LIBS zmp_link_keys Qt6::Core
  PRIVATE_LIBS zmp_control) # control::printable, the one escaping rule
target_include_directories(zmp_cli PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

# What both executables wire the same way: where the robot is, the default SVR model, the
# termination signals.
zmp_add_library(zmp_app_common
  SOURCES
    ConnectionTarget.cpp ConnectionTarget.h
    DefaultSvr.cpp DefaultSvr.h
    TerminationSignals.cpp TerminationSignals.h
  PUBLIC_LIBS zmp_cli zmp_link zmp_sim_transport zmp_robot zmp_control zmp_session Qt6::Core
  PRIVATE_LIBS zmp_resources)
target_include_directories(zmp_app_common PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
