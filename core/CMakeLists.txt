# core/: the library, everything but widgets. One static library per folder, named zmp_<folder>.
# gait, estimation, signal, robot, control: plain C++20 (+ Eigen, libsvm); no Qt.
# link, loop, session: may use Qt Core, Network, SerialPort, Sql; never Widgets.

configure_file(Version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/core/Version.h" @ONLY)
add_library(zmp_version INTERFACE)
target_include_directories(zmp_version INTERFACE "${CMAKE_CURRENT_BINARY_DIR}/generated")
add_subdirectory(session)
