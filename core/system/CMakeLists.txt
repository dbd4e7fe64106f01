# core/system: what the programs ask of the operating system (thread scheduling). No Qt.
zmp_add_library(zmp_system SOURCES ThreadScheduling.cpp ThreadScheduling.h)
