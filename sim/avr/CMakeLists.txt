# sim/avr/: the AVR board in simavr wired to the MuJoCo twin (docs/avr.md): the MCU running the
# firmware's ELF (AvrMcu), the servo pulses read as targets (ServoPulses), the EEPROM as
# programmed (EepromImage), the lock-step run loop (AvrBoardRig) and the firmware's counters read
# from its RAM by symbol (FirmwareCounters, ElfSymbol). Plain C++20 and POSIX
# against libsimavr (Debian: simavr, libsimavr-dev), no Qt.
find_path(SIMAVR_INCLUDE_DIR simavr/sim_avr.h)
find_library(SIMAVR_LIBRARY simavr)
if(NOT SIMAVR_INCLUDE_DIR OR NOT SIMAVR_LIBRARY)
  message(STATUS "libsimavr not found (Debian: simavr libsimavr-dev): zmp-avr-board and its "
    "tests are not built")
  return()
endif()
zmp_add_library(zmp_sim_avr
  SOURCES
    AvrMcu.cpp AvrMcu.h
    ServoPulses.cpp ServoPulses.h
    EepromImage.cpp EepromImage.h
    AvrBoardRig.cpp AvrBoardRig.h
    ElfSymbol.cpp ElfSymbol.h
    FirmwareCounters.cpp FirmwareCounters.h
  PUBLIC_LIBS zmp_sim)
# simavr's headers (included as <simavr/...>, beside the board's own) are C and not
# warning-clean under -Wpedantic: a system include.
target_include_directories(zmp_sim_avr SYSTEM PRIVATE "${SIMAVR_INCLUDE_DIR}")
target_include_directories(zmp_sim_avr PUBLIC "${PROJECT_SOURCE_DIR}/firmware/boards/avr")
target_link_libraries(zmp_sim_avr PRIVATE "${SIMAVR_LIBRARY}")
set(ZMP_SIM_AVR ON CACHE INTERNAL "zmp_sim_avr is built")
