# Integration tests: real executables, real pseudo-terminals, the real simulator.
zmp_add_test(tst_zmpctl_cli SOURCES zmpctl/tst_ZmpctlCli.cpp LABEL integration LIBS zmp_version)
target_compile_definitions(tst_zmpctl_cli PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>")
add_dependencies(tst_zmpctl_cli zmpctl)
zmp_add_test(tst_zmpctl_walk SOURCES zmpctl/tst_ZmpctlWalk.cpp LABEL integration
  LIBS zmp_session zmp_link_codec TIMEOUT 240)
target_compile_definitions(tst_zmpctl_walk PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>"
  ZMP_ROBOT_SIM_PATH="$<TARGET_FILE:zmp-robot-sim>")
add_dependencies(tst_zmpctl_walk zmpctl zmp-robot-sim)
zmp_add_test(tst_zmpctl_reference SOURCES zmpctl/tst_ZmpctlReference.cpp LABEL integration)
target_compile_definitions(tst_zmpctl_reference PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>")
add_dependencies(tst_zmpctl_reference zmpctl)
zmp_add_test(tst_zmpctl_filter_cop SOURCES zmpctl/tst_ZmpctlFilterCop.cpp LABEL integration)
target_compile_definitions(tst_zmpctl_filter_cop PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>")
add_dependencies(tst_zmpctl_filter_cop zmpctl)
zmp_add_test(tst_session_recorder SOURCES session/tst_SessionRecorder.cpp LABEL integration
  LIBS zmp_session SQLite::SQLite3)
zmp_add_test(tst_session_recorder_cli SOURCES zmpctl/tst_SessionRecorderCli.cpp LABEL integration
  LIBS zmp_session SQLite::SQLite3)
target_compile_definitions(tst_session_recorder_cli PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>")
# Replay on the robot's clock (issue 14): a lock-step simulator walk replays over its robot time.
zmp_add_test(tst_replay_robot_clock SOURCES session/tst_ReplayRobotClock.cpp LABEL integration
  LIBS zmp_balance zmp_sim_transport TIMEOUT 300)
# The console's background export writes what zmpctl session export writes (issue 14).
zmp_add_test(tst_session_export_job SOURCES session/tst_SessionExportJob.cpp LABEL integration
  LIBS zmp_session)
target_compile_definitions(tst_session_export_job PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>")
add_dependencies(tst_session_export_job zmpctl)
add_dependencies(tst_session_recorder_cli zmpctl)
zmp_add_test(tst_sim_robot_process SOURCES sim/tst_SimRobotProcess.cpp LABEL integration
  LIBS zmp_robot zmp_link_codec mujoco::mujoco Qt6::SerialPort Qt6::Network)
target_compile_definitions(tst_sim_robot_process PRIVATE
  ZMP_ROBOT_SIM_PATH="$<TARGET_FILE:zmp-robot-sim>")
add_dependencies(tst_sim_robot_process zmp-robot-sim)
zmp_add_test(tst_balance_loop_sim SOURCES loop/tst_BalanceLoopSim.cpp LABEL integration
  LIBS zmp_balance zmp_sim_transport TIMEOUT 180)
# The what-if re-run (issue 14): recorded walks of the simulator re-run bit for bit.
zmp_add_test(tst_whatif_run SOURCES loop/tst_WhatIfRun.cpp LABEL integration
  LIBS zmp_balance zmp_sim_transport TIMEOUT 600)
target_compile_definitions(tst_whatif_run PRIVATE
  ZMP_DEFAULT_SVR_MODEL="${PROJECT_SOURCE_DIR}/resources/control/default-svr.model")
zmp_add_test(tst_pty_link SOURCES link/tst_PtyLink.cpp LABEL integration LIBS zmp_link TIMEOUT 120)
zmp_add_test(tst_tcp_link SOURCES link/tst_TcpLink.cpp LABEL integration LIBS zmp_link)
zmp_add_test(tst_svr_cli SOURCES zmpctl/tst_SvrCli.cpp LABEL integration)
target_compile_definitions(tst_svr_cli PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>")
add_dependencies(tst_svr_cli zmpctl)
zmp_add_test(tst_zmpctl_gait_file SOURCES zmpctl/tst_ZmpctlGaitFile.cpp LABEL integration TIMEOUT 120)
target_compile_definitions(tst_zmpctl_gait_file PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>")
add_dependencies(tst_zmpctl_gait_file zmpctl)
zmp_add_test(tst_zmpctl_experiment SOURCES zmpctl/tst_ZmpctlExperiment.cpp LABEL integration
  TIMEOUT 900)
target_compile_definitions(tst_zmpctl_experiment PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>")
add_dependencies(tst_zmpctl_experiment zmpctl)
zmp_add_test(tst_zmpctl_sweep SOURCES zmpctl/tst_ZmpctlSweep.cpp LABEL integration
  LIBS Qt6::Gui Eigen3::Eigen TIMEOUT 900)
target_compile_definitions(tst_zmpctl_sweep PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>")
add_dependencies(tst_zmpctl_sweep zmpctl)
# docs/results.md's short runs (issue 15's "Done when"): each command there run, its output
# against the doc's block; what it printed, and the doc with it, in tst_ResultsDoc/ here.
zmp_add_test(tst_results_doc SOURCES zmpctl/tst_ResultsDoc.cpp LABEL integration
  LIBS zmp_session Qt6::Gui)
target_compile_definitions(tst_results_doc PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>"
  ZMP_RESULTS_DOC="${PROJECT_SOURCE_DIR}/docs/results.md"
  ZMP_RESULTS_DOC_ACTUAL="${CMAKE_CURRENT_BINARY_DIR}/tst_ResultsDoc")
add_dependencies(tst_results_doc zmpctl)
zmp_add_test(tst_zmpctl_messages SOURCES zmpctl/tst_ZmpctlMessages.cpp LABEL integration
  TIMEOUT 300)
target_compile_definitions(tst_zmpctl_messages PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>")
add_dependencies(tst_zmpctl_messages zmpctl)

# The command-line layer, files, output and input bounds (issue 12): the three programs run.
function(zmp_programs_test name source)
  zmp_add_test(${name} SOURCES ${source} LABEL integration LIBS ${ARGN} TIMEOUT 180)
  target_compile_definitions(${name} PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>"
    ZMP_CONSOLE_PATH="$<TARGET_FILE:zmp-console>"
    ZMP_ROBOT_SIM_PATH="$<TARGET_FILE:zmp-robot-sim>")
  add_dependencies(${name} zmpctl zmp-console zmp-robot-sim)
endfunction()
zmp_programs_test(tst_cli_options zmpctl/tst_CliOptions.cpp)
zmp_programs_test(tst_zmpctl_files zmpctl/tst_ZmpctlFiles.cpp zmp_session SQLite::SQLite3)
zmp_programs_test(tst_zmpctl_output zmpctl/tst_ZmpctlOutput.cpp)
zmp_programs_test(tst_zmpctl_bounds zmpctl/tst_ZmpctlBounds.cpp)
zmp_add_test(tst_sim_tcp_slot SOURCES sim/tst_SimTcpSlot.cpp LABEL integration
  LIBS zmp_link_codec Qt6::Network TIMEOUT 120)
target_compile_definitions(tst_sim_tcp_slot PRIVATE
  ZMP_ROBOT_SIM_PATH="$<TARGET_FILE:zmp-robot-sim>")
add_dependencies(tst_sim_tcp_slot zmp-robot-sim)
zmp_add_test(tst_connection_state SOURCES link/tst_ConnectionState.cpp LABEL integration
  LIBS zmp_link TIMEOUT 120)

# The authenticated link (issue 16): a keyed console, a keyed zmp-robot-sim, a tampering relay
# between them; zmpctl walk --key; zmpctl key new / list.
function(zmp_link_programs_test name source)
  zmp_add_test(${name} SOURCES ${source} LABEL integration LIBS ${ARGN} TIMEOUT 240)
  target_compile_definitions(${name} PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>"
    ZMP_ROBOT_SIM_PATH="$<TARGET_FILE:zmp-robot-sim>")
  add_dependencies(${name} zmpctl zmp-robot-sim)
endfunction()
zmp_link_programs_test(tst_auth_link link/tst_AuthLink.cpp zmp_link Qt6::Network)
zmp_link_programs_test(tst_link_keys link/tst_LinkKeys.cpp zmp_link_keys)

# Sessions chained through zmpctl (issue 14): export -> estimate, session estimate, hlaw --session.
zmp_add_test(tst_session_chain SOURCES zmpctl/tst_SessionChain.cpp LABEL integration
  LIBS zmp_session TIMEOUT 300)
target_compile_definitions(tst_session_chain PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>")
add_dependencies(tst_session_chain zmpctl)

# The firmware on its AVR in simavr with the MuJoCo twin (docs/avr.md): built when avr-gcc and
# libsimavr are there (scripts/setup installs both).
if(TARGET zmp-avr-board)
  zmp_add_test(tst_avr_board SOURCES avr/tst_AvrBoard.cpp LABEL integration
    LIBS zmp_link_codec zmp_robot Qt6::SerialPort TIMEOUT 600)
  target_compile_definitions(tst_avr_board PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>"
    ZMP_AVR_BOARD_PATH="$<TARGET_FILE:zmp-avr-board>" ZMP_AVR_FIRMWARE_PATH="${ZMP_AVR_FIRMWARE}")
  add_dependencies(tst_avr_board zmpctl zmp-avr-board)
endif()
# zmpctl session rerun (issue 14): a walk recorded by the simulator, re-run from the command line.
zmp_add_test(tst_session_rerun_cli SOURCES zmpctl/tst_SessionRerunCli.cpp LABEL integration
  TIMEOUT 600)
target_compile_definitions(tst_session_rerun_cli PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>")
add_dependencies(tst_session_rerun_cli zmpctl)
# zmpctl svr train --from-session on walks recorded under the PD teacher (issue 14).
zmp_add_test(tst_svr_from_session SOURCES zmpctl/tst_SvrFromSession.cpp LABEL integration TIMEOUT 600
  LIBS SQLite::SQLite3)
target_compile_definitions(tst_svr_from_session PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>")
add_dependencies(tst_svr_from_session zmpctl)

# How the balance correction reaches the measured ZMP on the simulated robot (issue 15,
# docs/controller.md): step responses, the sway mode, the filter's lag.
zmp_add_test(tst_correction_step_response SOURCES control/tst_CorrectionStepResponse.cpp
  LABEL integration LIBS zmp_sim zmp_control zmp_gait zmp_signal)
# The CoM-state PD walking the twin (issue 15): XN_RMS at least 10 % below no control; the
# default SVR, trained on it, at least 5 % below.
zmp_add_test(tst_com_state_walk SOURCES control/tst_ComStateWalk.cpp LABEL integration
  LIBS zmp_experiment TIMEOUT 600)
target_compile_definitions(tst_com_state_walk PRIVATE
  ZMP_DEFAULT_SVR_MODEL="${PROJECT_SOURCE_DIR}/resources/control/default-svr.model")
