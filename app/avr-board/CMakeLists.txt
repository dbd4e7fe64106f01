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
add_dependencies(zmp-avr-board zmp_avr_firmware)
add_custom_command(TARGET zmp-avr-board POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different "${ZMP_AVR_FIRMWARE}"
    "$<TARGET_FILE_DIR:zmp-avr-board>/zmp-avr-firmware.elf")
install(TARGETS zmp-avr-board RUNTIME DESTINATION bin)
