# Finds Qwt built for Qt 6 (>= 6.2). Defines Qwt::Qwt and Qwt_VERSION.
# Looks first for a system Qwt for Qt 6, then in the cache that scripts/setup-qwt builds
# (ZMP_QWT_ROOT, or $ZMP_CACHE_DIR / $XDG_CACHE_HOME/zmp-console / ~/.cache/zmp-console).
set(_qwt_hints "")
if(ZMP_QWT_ROOT)
  list(APPEND _qwt_hints "${ZMP_QWT_ROOT}")
endif()
if(DEFINED ENV{ZMP_CACHE_DIR})
  set(_qwt_cache "$ENV{ZMP_CACHE_DIR}")
elseif(DEFINED ENV{XDG_CACHE_HOME})
  set(_qwt_cache "$ENV{XDG_CACHE_HOME}/zmp-console")
else()
  set(_qwt_cache "$ENV{HOME}/.cache/zmp-console")
endif()
file(GLOB _qwt_cached LIST_DIRECTORIES true "${_qwt_cache}/qwt-*-qt${Qt6_VERSION}")
list(APPEND _qwt_hints ${_qwt_cached})

find_path(Qwt_INCLUDE_DIR NAMES qwt_plot.h
  HINTS ${_qwt_hints} PATH_SUFFIXES include qwt-qt6 qt6/qwt NO_CACHE)
find_library(Qwt_LIBRARY NAMES qwt-qt6 qwt
  HINTS ${_qwt_hints} PATH_SUFFIXES lib NO_CACHE)

if(Qwt_INCLUDE_DIR AND EXISTS "${Qwt_INCLUDE_DIR}/qwt_global.h")
  file(STRINGS "${Qwt_INCLUDE_DIR}/qwt_global.h" _qwt_version REGEX "define QWT_VERSION_STR")
  string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" Qwt_VERSION "${_qwt_version}")
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Qwt REQUIRED_VARS Qwt_LIBRARY Qwt_INCLUDE_DIR
  VERSION_VAR Qwt_VERSION
  REASON_FAILURE_MESSAGE "Qwt for Qt 6 was not found: run scripts/setup (it builds Qwt 6.3.0 into ${_qwt_cache})")
if(Qwt_FOUND AND NOT TARGET Qwt::Qwt)
  add_library(Qwt::Qwt SHARED IMPORTED)
  set_target_properties(Qwt::Qwt PROPERTIES
    IMPORTED_LOCATION "${Qwt_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${Qwt_INCLUDE_DIR}"
    INTERFACE_COMPILE_DEFINITIONS QWT_DLL
    INTERFACE_LINK_LIBRARIES "Qt6::Widgets;Qt6::Svg")
endif()
