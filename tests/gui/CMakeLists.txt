# GUI tests: offscreen (QT_QPA_PLATFORM=offscreen), each in its own process.
zmp_add_test(tst_main_window SOURCES tst_MainWindow.cpp LABEL gui LIBS zmp_console_app)
