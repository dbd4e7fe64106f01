# core/link: the console's side of the wire protocol (docs/protocol.md).
# zmp_link_codec: the thin C++ face of firmware/'s C99 codec (messages in SI units, encoder,
# decoder, the plausibility window); plain C++20 without Qt, so the simulator and tools can use
# it as the console does. The robot's side of the rules is firmware/'s (zmp_robot.h).
zmp_add_library(zmp_link_codec
  SOURCES
    Messages.h
    WireConversion.h WireConversion.cpp
    Encoder.h Encoder.cpp
    Decoder.h Decoder.cpp
    Authenticator.h Authenticator.cpp
    PlausibilityWindow.h PlausibilityWindow.cpp
  PUBLIC_LIBS zmp_firmware)

# zmp_link_keys: link keys on disk (zmpctl key, every program's --key); Qt Core alone, so the
# simulator reads its key without the console's transports.
zmp_add_library(zmp_link_keys
  SOURCES
    KeyFile.h KeyFile.cpp
  PUBLIC_LIBS zmp_link_codec Qt6::Core)

# zmp_link: transports (serial, TCP, in-process) and the Link on top of them (Qt Core, Network,
# SerialPort; never Widgets).
zmp_add_library(zmp_link
  SOURCES
    MonotonicClock.h
    DeviceIo.h
    OpenFault.h OpenFault.cpp
    Transport.h Transport.cpp
    SerialSettings.h
    LowLatency.h LowLatency.cpp
    SerialTransport.h SerialTransport.cpp
    TcpTransport.h TcpTransport.cpp
    InProcessTransport.h InProcessTransport.cpp
    RobotClock.h RobotClock.cpp
    LinkStatistics.h LinkStatistics.cpp
    LinkStatisticsJson.h LinkStatisticsJson.cpp
    LinkSettings.h
    Link.h Link.cpp
    ConnectionState.h ConnectionState.cpp
    ConnectionMonitor.h ConnectionMonitor.cpp
  PUBLIC_LIBS zmp_link_codec zmp_link_keys Qt6::Core Qt6::Network Qt6::SerialPort)
