# The robot's firmware for the AVR board (docs/avr.md), built with avr-gcc as a project of its
# own (the main build drives it as an ExternalProject with avr-gcc.cmake as its toolchain):
#  - zmp-avr-firmware.elf: firmware/'s protocol side on an ATmega2560 at 16 MHz;
#  - libzmp_protocol_328p.a: the protocol side alone, for an ATmega328P, only to measure it;
#  - sizes.txt: avr-size of both (docs/avr.md quotes it).
cmake_minimum_required(VERSION 3.25)
project(ZmpAvrFirmware C)

set(ZMP_ROBOT_DESCRIPTION "" CACHE FILEPATH "the robot description whose joint limits the firmware keeps")
set(firmware "${CMAKE_CURRENT_SOURCE_DIR}/../..")
set(protocol_sources
  ${firmware}/src/zmp_crc32c.c ${firmware}/src/zmp_payload.c ${firmware}/src/zmp_encoder.c
  ${firmware}/src/zmp_decoder.c ${firmware}/src/zmp_robot.c ${firmware}/src/zmp_siphash.c
  ${firmware}/src/zmp_auth.c)

# The joints' limits, from the robot description, in the wire's 1e-4 rad (rounded as
# sim/RobotEndpoint rounds them): the board clamps to the same limits as the simulated robot.
function(zmp_wire_units decimal out)
  if(NOT decimal MATCHES "^(-?)([0-9]+)(\\.([0-9]*))?$")
    message(FATAL_ERROR "${ZMP_ROBOT_DESCRIPTION}: joint limit '${decimal}' is not a plain decimal")
  endif()
  set(sign "${CMAKE_MATCH_1}")
  set(whole "${CMAKE_MATCH_2}")
  set(fraction "${CMAKE_MATCH_4}0000")
  string(SUBSTRING "${fraction}" 0 4 digits)
  string(SUBSTRING "${fraction}" 4 1 next)
  math(EXPR units "${whole} * 10000 + 1${digits} - 10000")
  if(next GREATER_EQUAL 5)
    math(EXPR units "${units} + 1")
  endif()
  set(${out} "${sign}${units}" PARENT_SCOPE)
endfunction()

file(READ "${ZMP_ROBOT_DESCRIPTION}" description)
set(wire_order left_hip left_knee left_ankle right_hip right_knee right_ankle lateral)
set(mins "")
set(maxs "")
set(index 0)
foreach(name IN LISTS wire_order)
  string(JSON joint_name GET "${description}" joints ${index} name)
  if(NOT joint_name STREQUAL name)
    message(FATAL_ERROR "${ZMP_ROBOT_DESCRIPTION}: joint ${index} is '${joint_name}', the wire's order wants '${name}'")
  endif()
  string(JSON lo GET "${description}" joints ${index} limits_rad min)
  string(JSON hi GET "${description}" joints ${index} limits_rad max)
  zmp_wire_units("${lo}" lo_units)
  zmp_wire_units("${hi}" hi_units)
  list(APPEND mins "${lo_units}")
  list(APPEND maxs "${hi_units}")
  math(EXPR index "${index} + 1")
endforeach()
list(JOIN mins ", " ZMP_AVR_MIN_LIST)
list(JOIN maxs ", " ZMP_AVR_MAX_LIST)
configure_file(zmp_avr_limits.h.in "${CMAKE_CURRENT_BINARY_DIR}/zmp_avr_limits.h" @ONLY)

set(common_flags -Os -Wall -Wextra -Werror -fno-common -ffunction-sections -fdata-sections)

add_executable(zmp-avr-firmware
  main.c board_clock.c board_forces.c board_key.c board_servos.c board_uart.c ${protocol_sources})
target_include_directories(zmp-avr-firmware PRIVATE "${firmware}/include" "${firmware}/src"
  "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}")
target_compile_definitions(zmp-avr-firmware PRIVATE F_CPU=16000000UL)
target_compile_options(zmp-avr-firmware PRIVATE -mmcu=atmega2560 ${common_flags})
# zmp_avr_counters: read from outside only (main.c), kept through --gc-sections.
target_link_options(zmp-avr-firmware PRIVATE -mmcu=atmega2560 -Wl,--gc-sections
  -Wl,--undefined=zmp_avr_counters)
set_target_properties(zmp-avr-firmware PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)

# The protocol side alone for an ATmega328P (32 KB flash, 2 KB RAM): its code and static data,
# and the robot's state (a zmp_robot, which the board's firmware owns).
add_library(zmp_protocol_328p STATIC ${protocol_sources} protocol_state.c)
target_include_directories(zmp_protocol_328p PRIVATE "${firmware}/include" "${firmware}/src")
target_compile_options(zmp_protocol_328p PRIVATE -mmcu=atmega328p ${common_flags})
set_target_properties(zmp_protocol_328p PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)

add_custom_command(OUTPUT sizes.txt
  COMMAND ${ZMP_AVR_SIZE} --format=avr --mcu=atmega2560 $<TARGET_FILE:zmp-avr-firmware> > sizes.txt
  COMMAND ${ZMP_AVR_SIZE} -t $<TARGET_FILE:zmp_protocol_328p> >> sizes.txt
  DEPENDS zmp-avr-firmware zmp_protocol_328p
  COMMENT "avr-size of the AVR firmware and of the protocol side for an ATmega328P")
add_custom_target(zmp_avr_sizes ALL DEPENDS sizes.txt)
