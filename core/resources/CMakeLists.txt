# zmp_resources: where a program finds its resource files (ResourceLocator). Plain C++20, no Qt.
# The source tree's resources/ is a candidate only for programs running inside this build tree.
zmp_add_library(zmp_resources SOURCES ResourceLocator.cpp ResourceLocator.h)
target_compile_definitions(zmp_resources PRIVATE
  ZMP_SOURCE_RESOURCES="${PROJECT_SOURCE_DIR}/resources" ZMP_BINARY_DIR="${PROJECT_BINARY_DIR}")
