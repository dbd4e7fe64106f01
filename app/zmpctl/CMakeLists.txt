# zmpctl: core from the command line. One file a subcommand; CommandTable.cpp lists them.
# Each part adds its own target_sources / target_link_libraries block below.
add_executable(zmpctl
  main.cpp
  Command.h
  CommandTable.cpp
  SubcommandTable.cpp SubcommandTable.h
  InfoCommand.cpp)
target_include_directories(zmpctl PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(zmpctl PRIVATE zmp_cli Qt6::Core zmp_version Eigen3::Eigen LibSVM::LibSVM SQLite::SQLite3 mujoco::mujoco)
zmp_warnings(zmpctl)
install(TARGETS zmpctl RUNTIME DESTINATION bin)

# reference, estimate, hlaw (issue 3)
target_sources(zmpctl PRIVATE ReferenceCommand.cpp EstimateCommand.cpp HlawCommand.cpp)
target_link_libraries(zmpctl PRIVATE zmp_gait zmp_estimation)

# filter, cop (issue 4)
target_sources(zmpctl PRIVATE NumericCsv.cpp NumericCsv.h LineInput.cpp LineInput.h FilterCommand.cpp CopCommand.cpp)
target_link_libraries(zmpctl PRIVATE zmp_signal zmp_robot)

# session (recording)
target_sources(zmpctl PRIVATE SessionCommand.cpp SessionSubcommands.h SessionSubcommands.cpp
  SessionInfoCommand.cpp SessionExportCommand.cpp SessionMetricsCommand.cpp SessionListCommand.cpp
  SessionNoteCommand.cpp)
target_link_libraries(zmpctl PRIVATE zmp_session)
# session estimate, hlaw --session (issue 14): eqs. 9-10 and the H law from recorded walks.
target_sources(zmpctl PRIVATE SessionEstimateCommand.cpp SessionSwingInput.cpp SessionSwingInput.h)
# session rerun (issue 14): a recorded walk through a fresh pipeline (loop::WhatIfRun).
target_sources(zmpctl PRIVATE SessionRerunCommand.cpp SessionRerunRecording.cpp
  SessionRerunRecording.h)

# walk (issue 8)
target_sources(zmpctl PRIVATE WalkCommand.cpp WalkOptions.cpp WalkOptions.h GaitOption.cpp GaitOption.h)
target_link_libraries(zmpctl PRIVATE zmp_balance zmp_app_common zmp_session zmp_resources)
# svr: SVR controller models (core/control).
target_sources(zmpctl PRIVATE SvrCommand.cpp SvrCommand.h SvrInfoCommand.cpp SvrPredictCommand.cpp SvrTrainCommand.cpp)
target_link_libraries(zmpctl PRIVATE zmp_control)
# experiment: the paper's experiments on the simulated robot (issue 15)
# (core/experiment; sweep and figures draw with Qwt offscreen: widgets/FigurePlot, SweepHeatMap)
target_sources(zmpctl PRIVATE ExperimentCommand.cpp ExperimentOptions.cpp ExperimentOptions.h
  ExperimentTable1Command.cpp ExperimentTable2Command.cpp ExperimentSweepCommand.cpp
  ExperimentFiguresCommand.cpp)
target_link_libraries(zmpctl PRIVATE zmp_experiment zmp_plot_files zmp_app_common Qt6::Widgets)

# key (issue 16): the link's keys
target_sources(zmpctl PRIVATE KeyCommand.cpp)
target_link_libraries(zmpctl PRIVATE zmp_link_keys)
