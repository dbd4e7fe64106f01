# The window lives in a library so the GUI tests can open it; main.cpp only starts it.
zmp_add_library(zmp_console_app
  SOURCES
    AnalysisWiring.cpp AnalysisWiring.h
    ApplicationSetup.cpp ApplicationSetup.h
    BrowserWiring.cpp BrowserWiring.h
    CsvExportRunner.cpp CsvExportRunner.h
    ConsoleOptions.cpp ConsoleOptions.h
    ConnectionDocks.cpp ConnectionDocks.h
    DisplayGuard.cpp DisplayGuard.h
    ConsoleSession.cpp ConsoleSession.h
    ExperimentsWiring.cpp ExperimentsWiring.h
    LetGoGuard.cpp LetGoGuard.h
    MainWindow.cpp MainWindow.h
    ScriptedWalk.cpp ScriptedWalk.h
    ReplayWindow.cpp ReplayWindow.h
    RecentSessions.cpp RecentSessions.h
    RerunWiring.cpp RerunWiring.h
    SessionWiring.cpp SessionWiring.h
    TrainingWiring.cpp TrainingWiring.h
    UserGuideLocation.cpp UserGuideLocation.h
    WindowMenus.cpp WindowMenus.h
  PUBLIC_LIBS zmp_widgets zmp_balance zmp_app_common zmp_cli zmp_session zmp_resources Qt6::Widgets zmp_version)
target_include_directories(zmp_console_app PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(zmp-console main.cpp)
target_link_libraries(zmp-console PRIVATE zmp_console_app)
zmp_warnings(zmp-console)
install(TARGETS zmp-console RUNTIME DESTINATION bin)
