# zmp_estimation: alpha from a CoM (eq. 6), alpha_e and H_e from swing-phase ZMP (eqs. 9-10),
# the H law's least-squares line. Plain C++20 with Eigen, no Qt.
zmp_add_library(zmp_estimation SOURCES
  AlphaFromCom.cpp AlphaFromCom.h
  EstimationError.h
  HLawFit.cpp HLawFit.h
  SwingEstimate.cpp SwingEstimate.h
  PUBLIC_LIBS zmp_gait
  PRIVATE_LIBS Eigen3::Eigen)
# No Qt here: keep CMake's global AUTOMOC away.
set_target_properties(zmp_estimation PROPERTIES AUTOMOC OFF)
