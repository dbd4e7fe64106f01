# GUI tests: offscreen (QT_QPA_PLATFORM=offscreen), each in its own process.
zmp_add_test(tst_main_window SOURCES console/tst_MainWindow.cpp LABEL gui LIBS zmp_console_app TIMEOUT 120)
zmp_add_test(tst_live_plots SOURCES widgets/tst_LivePlots.cpp LABEL gui LIBS zmp_widgets)
# The plots' colours in both palettes against WCAG 2's contrast ratio (finding: the dark palette
# hid the foot's edges, the step numbers and the designed angles).
zmp_add_test(tst_plot_colours SOURCES widgets/tst_PlotColours.cpp LABEL gui LIBS zmp_widgets)
# The Walk panel's words: outcomes, step counts, a hold after a loss once the link is back.
zmp_add_test(tst_walk_panel SOURCES widgets/tst_WalkPanel.cpp LABEL gui LIBS zmp_widgets)
zmp_add_test(tst_plot_scales SOURCES widgets/tst_PlotScales.cpp LABEL gui LIBS zmp_widgets zmp_sim_transport
  TIMEOUT 180)
zmp_add_test(tst_metrics_table SOURCES widgets/tst_MetricsTable.cpp LABEL gui LIBS zmp_widgets)
zmp_add_test(tst_parameter_panel SOURCES widgets/tst_ParameterPanel.cpp LABEL gui LIBS zmp_widgets)
zmp_add_test(tst_reference_preview SOURCES widgets/tst_ReferencePreview.cpp LABEL gui LIBS zmp_widgets)
zmp_add_test(tst_controller_panel SOURCES widgets/tst_ControllerPanel.cpp LABEL gui LIBS zmp_widgets)
zmp_add_test(tst_console_cli SOURCES console/tst_ConsoleCli.cpp LABEL gui LIBS zmp_session zmp_link_codec TIMEOUT 180)
target_compile_definitions(tst_console_cli PRIVATE ZMP_CONSOLE_PATH="$<TARGET_FILE:zmp-console>"
  ZMP_ROBOT_SIM_PATH="$<TARGET_FILE:zmp-robot-sim>")
add_dependencies(tst_console_cli zmp-console zmp-robot-sim)
zmp_add_test(tst_session_browser SOURCES widgets/tst_SessionBrowser.cpp LABEL gui LIBS zmp_widgets)
zmp_add_test(tst_gait_selector SOURCES widgets/tst_GaitSelector.cpp LABEL gui LIBS zmp_widgets)
zmp_add_test(tst_console_gait SOURCES console/tst_ConsoleGait.cpp LABEL gui LIBS zmp_console_app TIMEOUT 120)
zmp_add_test(tst_console_recording_summary SOURCES console/tst_ConsoleRecordingSummary.cpp LABEL gui
  LIBS zmp_console_app TIMEOUT 300)
zmp_add_test(tst_walk_buttons SOURCES console/tst_WalkButtons.cpp LABEL gui LIBS zmp_console_app TIMEOUT 300)
zmp_add_test(tst_connection_panel SOURCES widgets/tst_ConnectionPanel.cpp LABEL gui LIBS zmp_widgets)
zmp_add_test(tst_connection_docks SOURCES console/tst_ConnectionDocks.cpp LABEL gui LIBS zmp_console_app TIMEOUT 180)
zmp_add_test(tst_connection_choice SOURCES console/tst_ConnectionChoice.cpp LABEL gui LIBS zmp_console_app
  TIMEOUT 300)
target_compile_definitions(tst_connection_choice PRIVATE ZMP_ROBOT_SIM_PATH="$<TARGET_FILE:zmp-robot-sim>")
add_dependencies(tst_connection_choice zmp-robot-sim)
zmp_add_test(tst_export_plots_dialog SOURCES console/tst_ExportPlotsDialog.cpp LABEL gui
  LIBS zmp_console_app TIMEOUT 300)
zmp_add_test(tst_emergency_stop SOURCES console/tst_EmergencyStop.cpp LABEL gui LIBS zmp_console_app TIMEOUT 180)
zmp_add_test(tst_let_go SOURCES console/tst_LetGo.cpp LABEL gui LIBS zmp_console_app TIMEOUT 300)
zmp_add_test(tst_screenshots SOURCES console/tst_Screenshots.cpp LABEL gui LIBS zmp_console_app TIMEOUT 300)
zmp_add_test(tst_session_export SOURCES console/tst_SessionExport.cpp LABEL gui LIBS zmp_console_app TIMEOUT 300)
zmp_add_test(tst_replay_window SOURCES console/tst_ReplayWindow.cpp LABEL gui LIBS zmp_console_app TIMEOUT 120)
target_compile_definitions(tst_replay_window PRIVATE ZMP_CONSOLE_PATH="$<TARGET_FILE:zmp-console>")
add_dependencies(tst_replay_window zmp-console)
# Estimate α and H, the H law (issue 14): the widgets on walks the real simulator records
# (zmpctl walk --simulate --record), checked against zmpctl session estimate; the menu's wiring.
zmp_add_test(tst_session_analysis SOURCES widgets/tst_SessionAnalysis.cpp LABEL gui LIBS zmp_widgets
  TIMEOUT 600)
target_compile_definitions(tst_session_analysis PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>")
add_dependencies(tst_session_analysis zmpctl)
zmp_add_test(tst_analysis_wiring SOURCES console/tst_AnalysisWiring.cpp LABEL gui LIBS zmp_console_app
  TIMEOUT 120)
# The what-if re-run from a replay window (issue 14): a walk of the simulator re-run with another
# reference, both walks overlaid and their indexes side by side.
zmp_add_test(tst_rerun_window SOURCES console/tst_RerunWindow.cpp LABEL gui
  LIBS zmp_console_app zmp_sim_transport TIMEOUT 300)
# The console's SVR training (issue 14): trained from recorded PD walks of the simulator, a
# second training cancelled.
zmp_add_test(tst_svr_training SOURCES console/tst_SvrTraining.cpp LABEL gui
  LIBS zmp_console_app zmp_sim_transport TIMEOUT 600)
# The Experiments menu (issue 15): a short Table 2 from the menu against zmpctl experiment --json
# (a process), Cancel of a sweep, the sessions' folder in the browser.
zmp_add_test(tst_experiments SOURCES console/tst_Experiments.cpp LABEL gui LIBS zmp_console_app
  TIMEOUT 900)
target_compile_definitions(tst_experiments PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>")
add_dependencies(tst_experiments zmpctl)
# The window at 1366x768, 1280x720 and 1920x1080 with fresh settings (the offscreen platform's
# screens, which the test sets itself): docks as wide as their content, the Sessions table's
# rows, every button in reach, the separator above the bottom docks movable.
zmp_add_test(tst_console_layout SOURCES console/tst_ConsoleLayout.cpp LABEL gui LIBS zmp_console_app)
