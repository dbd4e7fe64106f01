# app/: thin executables that only wire core/ and widgets/ together.
add_subdirectory(console)
add_subdirectory(zmpctl)
