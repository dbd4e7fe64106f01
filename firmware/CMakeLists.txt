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
  src/zmp_robot.c)
target_include_directories(zmp_firmware PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
set_target_properties(zmp_firmware PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF
  POSITION_INDEPENDENT_CODE ON)
zmp_warnings(zmp_firmware)

# The codec's own host test suite, in C like the codec (no Qt: a board's toolchain can run it).
if(ZMP_BUILD_TESTS)
  add_executable(tst_firmware_wire tests/test_wire.c)
  target_link_libraries(tst_firmware_wire PRIVATE zmp_firmware)
  set_target_properties(tst_firmware_wire PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
  zmp_warnings(tst_firmware_wire)
  add_test(NAME tst_firmware_wire COMMAND tst_firmware_wire)
  set_tests_properties(tst_firmware_wire PROPERTIES LABELS unit TIMEOUT 60)
endif()
