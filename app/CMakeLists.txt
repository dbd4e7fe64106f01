# app/: thin executables that only wire core/ and widgets/ together.
add_subdirectory(common)
add_subdirectory(console)
add_subdirectory(zmpctl)
add_subdirectory(robot-sim)
add_subdirectory(avr-board)
