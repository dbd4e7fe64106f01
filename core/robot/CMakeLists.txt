# zmp_robot: the robot description and its loader, kinematics, force sensing and CoP.
# Plain C++20 with Eigen; nlohmann-json only inside the loader. No Qt.

# The default description is compiled in, so that it needs no file at run time.
set(paper_robot_json "${PROJECT_SOURCE_DIR}/resources/robot/paper-robot.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${paper_robot_json}")
file(READ "${paper_robot_json}" ZMP_PAPER_ROBOT_JSON)
configure_file(PaperRobotJson.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/PaperRobotJson.cpp" @ONLY)

zmp_add_library(zmp_robot
  SOURCES
    Topology.cpp Topology.h
    RobotDescription.cpp RobotDescription.h
    DescriptionError.cpp DescriptionError.h
    JsonCursor.cpp JsonCursor.h
    DescriptionLoader.cpp DescriptionLoader.h
    Planar.h
    Kinematics.cpp Kinematics.h
    LegInverseKinematics.cpp LegInverseKinematics.h
    ForceCalibration.cpp ForceCalibration.h
    CenterOfPressure.cpp CenterOfPressure.h
    "${CMAKE_CURRENT_BINARY_DIR}/PaperRobotJson.cpp"
  PUBLIC_LIBS Eigen3::Eigen
  PRIVATE_LIBS nlohmann_json::nlohmann_json zmp_control)

install(FILES "${paper_robot_json}" DESTINATION share/zmp-console/robot)
