# Qt Test suites, registered with ctest under the labels unit, integration and gui.
add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(gui)
add_subdirectory(bench)
