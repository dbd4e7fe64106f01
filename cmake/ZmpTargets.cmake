# Helpers that give every target of the project the same warnings and the same shape.

# zmp_warnings(<target>): -Wall -Wextra -Wpedantic (and a few more), -Werror when ZMP_WERROR.
function(zmp_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference>
    $<$<COMPILE_LANG_AND_ID:C,GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes>)
  if(ZMP_WERROR)
    # GCC 12's -Wrestrict misfires at -O2/-O3 in C++20 on `"text" + std::string` inside
    # libstdc++'s char_traits ("__builtin_memcpy accessing 9223372036854775810 or more bytes ...
    # may overlap"); a known compiler false positive, gone in GCC 13. It stays a warning there,
    # not an error, so that the optimised build in CI (the ci preset) can be -Werror at all.
    # -Wnull-dereference acts only when optimising; at -O2/-O3 GCC 12 reports "potential null
    # pointer dereference" inside libstdc++ (streambuf, stl_construct, vector::operator[] on a
    # vector it cannot prove non-empty) where none can happen. Also kept a warning, not an error.
    target_compile_options(${target} PRIVATE -Werror
      $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-error=restrict>
      $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-error=null-dereference>)
  endif()
endfunction()

# zmp_add_library(<name> SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# A static library of core/ (or widgets/); its sources include each other as "<folder>/File.h"
# relative to the folder that holds the library's folder.
function(zmp_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  zmp_warnings(${name})
endfunction()

# zmp_add_test(<name> SOURCES ... LABEL unit|integration|gui [LIBS ...] [TIMEOUT s (at least 300)] [ENV ...])
# A Qt Test executable registered with ctest. GUI tests run offscreen.
function(zmp_add_test name)
  cmake_parse_arguments(ARG "" "LABEL;TIMEOUT" "SOURCES;LIBS;ENV" ${ARGN})
  if(NOT ARG_LABEL MATCHES "^(unit|integration|gui)$")
    message(FATAL_ERROR "zmp_add_test(${name}): LABEL must be unit, integration or gui")
  endif()
  # The timeout is a failsafe against a hang, not a measure of speed: generous, and four times
  # that under the sanitizers (ASan and UBSan run the same code several times slower).
  if(NOT ARG_TIMEOUT OR ARG_TIMEOUT LESS 300)
    set(ARG_TIMEOUT 300)
  endif()
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * 4")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE Qt6::Test ${ARG_LIBS})
  # Shared test helpers (program runner, oracles, robot sides) live in tests/support.
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
  target_compile_definitions(${name} PRIVATE
    ZMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ZMP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  zmp_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  set(env "QT_QPA_PLATFORM=offscreen" ${ARG_ENV})
  set_tests_properties(${name} PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "${env}")
endfunction()

# zmp_add_benchmark(<name> SOURCES ... [LIBS ...])
# A Google Benchmark executable, put in <build>/bench/ where scripts/bench runs them all.
function(zmp_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  if(NOT ZMP_BUILD_BENCHMARKS)
    return()
  endif()
  find_package(benchmark REQUIRED)
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE benchmark::benchmark ${ARG_LIBS})
  # Benchmarks share the tests' helpers (oracles, protocol noise) in tests/support.
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bench")
  zmp_warnings(${name})
endfunction()
