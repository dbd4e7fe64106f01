# GUI tests: offscreen (QT_QPA_PLATFORM=offscreen), each in its own process.
zmp_add_test(tst_main_window SOURCES tst_MainWindow.cpp LABEL gui LIBS zmp_console_app TIMEOUT 120)
zmp_add_test(tst_live_plots SOURCES tst_LivePlots.cpp LABEL gui LIBS zmp_widgets)
zmp_add_test(tst_parameter_panel SOURCES tst_ParameterPanel.cpp LABEL gui LIBS zmp_widgets)
zmp_add_test(tst_console_cli SOURCES tst_ConsoleCli.cpp LABEL gui LIBS zmp_session TIMEOUT 120)
target_compile_definitions(tst_console_cli PRIVATE ZMP_CONSOLE_PATH="$<TARGET_FILE:zmp-console>")
add_dependencies(tst_console_cli zmp-console)
