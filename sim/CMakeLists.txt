# sim/: the simulated robot (docs/simulator.md). zmp_sim: the MuJoCo model written from the robot
# description, the servo and sensor models (SimulatedRobot, SI in and out), the robot's side of
# the wire protocol on top (RobotEndpoint: firmware/'s robot side, zmp_robot.h, on the simulated robot), and what serves it on a
# pseudo-terminal or a TCP port. Plain C++20 and POSIX, no Qt.
zmp_add_library(zmp_sim
  SOURCES
    SimConfig.h
    StandingPose.cpp StandingPose.h
    MjcfWriter.cpp MjcfWriter.h
    MujocoModel.cpp MujocoModel.h
    NoiseSource.cpp NoiseSource.h
    SensorModel.cpp SensorModel.h
    ServoModel.cpp ServoModel.h
    SimulatedRobot.cpp SimulatedRobot.h
    RobotEndpoint.cpp RobotEndpoint.h
    RobotCounters.cpp RobotCounters.h
    Disturbance.cpp Disturbance.h
    DisturbanceInbox.cpp DisturbanceInbox.h
    Simulator.cpp Simulator.h
    SerialLine.h
    BytePort.h
    PosixWait.cpp PosixWait.h
    PtyPort.cpp PtyPort.h
    TcpPort.cpp TcpPort.h
    SimServer.cpp SimServer.h
  PUBLIC_LIBS zmp_robot zmp_link_codec mujoco::mujoco Eigen3::Eigen)

# The simulator as a link transport for the console (zmp-console --simulate, zmpctl walk
# --simulate, the loop's tests): Qt, so a library of its own.
zmp_add_library(zmp_sim_transport
  SOURCES SimTransport.cpp SimTransport.h
  PUBLIC_LIBS zmp_sim zmp_link Qt6::Core)
add_subdirectory(avr)
