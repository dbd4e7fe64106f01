# core/: the library, everything but widgets. One static library per folder, named zmp_<folder>.
# gait, estimation, signal, robot, control: plain C++20 (+ Eigen, libsvm); no Qt.
# link, loop, session: may use Qt Core, Network, SerialPort, Sql; never Widgets.

configure_file(Version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/core/Version.h" @ONLY)
add_library(zmp_version INTERFACE)
target_include_directories(zmp_version INTERFACE "${CMAKE_CURRENT_BINARY_DIR}/generated")

# The record types every part shares (the session library proper is in session/).
add_library(zmp_session_types INTERFACE)
target_include_directories(zmp_session_types INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(loop)
add_subdirectory(robot)
add_subdirectory(link)
add_subdirectory(signal)
add_subdirectory(gait)
add_subdirectory(estimation)
add_subdirectory(control)
add_subdirectory(session)
add_subdirectory(system)
add_subdirectory(resources)
add_subdirectory(experiment)
