# zmp_gait: the X_ZMP / X_CoM references (eqs. 2, 4-5, 7-8), the H law (eq. 11) and the gait
# timing. Plain C++20, no Qt.
zmp_add_library(zmp_gait SOURCES
  ClosedFormReference.cpp ClosedFormReference.h
  GaitClock.cpp GaitClock.h
  HLaw.cpp HLaw.h
  ParameterCheck.cpp ParameterCheck.h
  Reference.cpp Reference.h
  ReferenceKind.cpp ReferenceKind.h
  ReferenceParameters.cpp ReferenceParameters.h
  ReferenceShape.cpp ReferenceShape.h
  SeriesReference.cpp SeriesReference.h)
# No Qt here: keep CMake's global AUTOMOC away.
set_target_properties(zmp_gait PROPERTIES AUTOMOC OFF)

# The designed walking gait (issue 8): joint trajectories by the legs' inverse kinematics.
target_sources(zmp_gait PRIVATE ComPath.cpp ComPath.h FlatFeet.cpp FlatFeet.h Gait.cpp Gait.h Quintic.cpp Quintic.h
  WalkingGait.cpp WalkingGait.h)
# The gait from file (issue 8): a recorded cycle, time-scaled and scaled to the robot.
target_sources(zmp_gait PRIVATE GaitCycle.cpp GaitCycle.h PeriodicSpline.cpp PeriodicSpline.h
  RecordedGait.cpp RecordedGait.h)
# The human gait (issue 15): a recorded cycle with its own body motion.
target_sources(zmp_gait PRIVATE HumanGait.cpp HumanGait.h)
target_link_libraries(zmp_gait PUBLIC zmp_robot)
# The bounded reading of every text input (control/TextFile.h: one home for the bounds).
target_link_libraries(zmp_gait PRIVATE zmp_control)
