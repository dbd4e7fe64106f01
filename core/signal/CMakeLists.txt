# zmp_signal: filters for the force sensors (Butterworth low-pass, section V). Plain C++20; no Qt.
zmp_add_library(zmp_signal
  SOURCES
    Biquad.cpp Biquad.h
    ButterworthDesign.cpp ButterworthDesign.h
    ButterworthLowPass.cpp ButterworthLowPass.h)
