cmake_minimum_required(VERSION 3.25)
project(ZmpConsole
  VERSION 0.1.0
  DESCRIPTION "Operator console for the sagittal-plane ZMP balance of a small biped robot"
  LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

option(ZMP_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(ZMP_BUILD_TESTS "Build the test suites" ON)
option(ZMP_BUILD_BENCHMARKS "Build the benchmarks" ON)

include(ZmpTargets)

# Installed programs find the private copy of Qwt that the Debian package carries (Debian 12 has
# no Qwt for Qt 6) through a RUNPATH relative to themselves, so any prefix works; the build tree
# keeps its absolute RPATH. RUNPATH (new dtags), not RPATH, so LD_LIBRARY_PATH still overrides.
set(ZMP_PRIVATE_LIBDIR "lib/${CMAKE_LIBRARY_ARCHITECTURE}/zmp-console")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${ZMP_PRIVATE_LIBDIR}")
add_link_options("LINKER:--enable-new-dtags")

# Dependencies (scripts/setup installs them on Debian 12; docs/install.md).
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets SerialPort Network Sql Svg Test)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(LibSVM 3.24 REQUIRED)
find_package(Qwt 6.2 REQUIRED)
find_package(mujoco REQUIRED)

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

enable_testing()

add_subdirectory(firmware)
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(widgets)
add_subdirectory(app)
add_subdirectory(packaging)
if(ZMP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
