# firmware/: the robot's side of the wire protocol (docs/protocol.md) in portable C99, without
# dynamic allocation. The console and the simulator link this same library (core/link's C++
# face): one wire format, one implementation.
add_library(zmp_firmware STATIC
  include/zmp_wire.h
  src/zmp_bytes.h
  src/zmp_crc32c.c
  src/zmp_payload.c
  src/zmp_encoder.c
  src/zmp_decoder.c
  include/zmp_robot.h
  src/zmp_robot.c
  include/zmp_mac.h
  src/zmp_siphash.c
  include/zmp_auth.h
  src/zmp_auth.c)
target_include_directories(zmp_firmware PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
set_target_properties(zmp_firmware PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF
  POSITION_INDEPENDENT_CODE ON)
zmp_warnings(zmp_firmware)

# The firmware's own host test suites, in C like the firmware (no Qt: a board's toolchain can
# run them).
if(ZMP_BUILD_TESTS)
  function(zmp_firmware_test name source)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE zmp_firmware)
    set_target_properties(${name} PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
    zmp_warnings(${name})
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS unit TIMEOUT 60)
  endfunction()
  zmp_firmware_test(tst_firmware_wire tests/test_wire.c)
  zmp_firmware_test(tst_firmware_siphash tests/test_siphash.c)
  zmp_firmware_test(tst_firmware_auth tests/test_auth.c)
  zmp_firmware_test(tst_firmware_robot_hello tests/test_robot_hello.c)
  # The MAC checked against an independent implementation: libsodium's crypto_shorthash is
  # SipHash-2-4 with a 64-bit tag (Debian: libsodium-dev; tests only, never the product).
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
  zmp_firmware_test(tst_firmware_siphash_libsodium tests/test_siphash_libsodium.c)
  target_link_libraries(tst_firmware_siphash_libsodium PRIVATE PkgConfig::SODIUM)
endif()

# The firmware on the AVR board (firmware/boards/avr, docs/avr.md): a build of its own with
# avr-gcc, driven from here. Without avr-gcc it is left out, and so are zmp-avr-board's tests
# (scripts/setup installs gcc-avr, so our machines build and test it).
find_program(ZMP_AVR_GCC avr-gcc)
if(ZMP_AVR_GCC)
  include(ExternalProject)
  set(ZMP_AVR_BINARY_DIR "${CMAKE_CURRENT_BINARY_DIR}/boards/avr")
  set(ZMP_AVR_FIRMWARE "${ZMP_AVR_BINARY_DIR}/zmp-avr-firmware.elf" CACHE INTERNAL "")
  ExternalProject_Add(zmp_avr_firmware
    SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/boards/avr"
    BINARY_DIR "${ZMP_AVR_BINARY_DIR}"
    CMAKE_ARGS
      -DCMAKE_TOOLCHAIN_FILE=${CMAKE_CURRENT_SOURCE_DIR}/boards/avr/avr-gcc.cmake
      -DZMP_ROBOT_DESCRIPTION=${PROJECT_SOURCE_DIR}/resources/robot/paper-robot.json
      -DCMAKE_BUILD_TYPE=MinSizeRel
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS "${ZMP_AVR_FIRMWARE}")
  install(FILES "${ZMP_AVR_FIRMWARE}" DESTINATION share/zmp-console/avr)
else()
  message(STATUS "avr-gcc not found (Debian: gcc-avr avr-libc binutils-avr): the AVR firmware, "
    "zmp-avr-board and their tests are not built")
endif()
