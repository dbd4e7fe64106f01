# core/link: the console's side of the wire protocol (docs/protocol.md).
# zmp_link_codec: the thin C++ face of firmware/'s C99 codec (messages in SI units, encoder,
# decoder); plain C++20 without Qt, so the simulator and tools can use it as the console does.
zmp_add_library(zmp_link_codec
  SOURCES
    Messages.h
    WireConversion.h WireConversion.cpp
    Encoder.h Encoder.cpp
    Decoder.h Decoder.cpp
  PUBLIC_LIBS zmp_firmware)
