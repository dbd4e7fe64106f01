# zmp-avr-board: the AVR firmware in simavr with the MuJoCo twin, on a pseudo-terminal
# (docs/avr.md). Built when both avr-gcc (the firmware) and libsimavr (sim/avr) are there; the
# firmware's ELF is put beside the program, where it looks for it first.
if(NOT ZMP_SIM_AVR OR NOT TARGET zmp_avr_firmware)
  return()
endif()
add_executable(zmp-avr-board
  main.cpp
  AvrBoardOptions.cpp AvrBoardOptions.h)
target_include_directories(zmp-avr-board PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(zmp-avr-board PRIVATE zmp_cli zmp_sim_avr zmp_robot zmp_version Qt6::Core)
zmp_warnings(zmp-avr-board)
# Copied at every build (the firmware's own build decides whether it changed).
add_custom_target(zmp_avr_firmware_beside_board ALL
  COMMAND ${CMAKE_COMMAND} -E copy_if_different "${ZMP_AVR_FIRMWARE}"
    "${CMAKE_CURRENT_BINARY_DIR}/zmp-avr-firmware.elf"
  DEPENDS zmp_avr_firmware
  COMMENT "zmp-avr-firmware.elf beside zmp-avr-board")
add_dependencies(zmp-avr-board zmp_avr_firmware_beside_board)
install(TARGETS zmp-avr-board RUNTIME DESTINATION bin)
