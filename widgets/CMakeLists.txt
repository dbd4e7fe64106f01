# widgets/: reusable Qt widgets of the console. Knows core's types, never app/.
zmp_add_library(zmp_widgets
  SOURCES
    AboutDialog.cpp AboutDialog.h
  PUBLIC_LIBS Qt6::Widgets Qwt::Qwt zmp_version)
