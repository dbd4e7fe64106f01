# The cross toolchain for the AVR board (Debian: gcc-avr, binutils-avr, avr-libc).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR avr)
find_program(CMAKE_C_COMPILER avr-gcc REQUIRED)
find_program(CMAKE_AR avr-ar REQUIRED)
find_program(CMAKE_RANLIB avr-ranlib REQUIRED)
find_program(ZMP_AVR_SIZE avr-size REQUIRED)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(CMAKE_EXECUTABLE_SUFFIX_C ".elf")
