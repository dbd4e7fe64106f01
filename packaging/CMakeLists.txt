# Packaging: the Debian package (scripts/package runs cpack; docs/install.md). Everything the
# installed programs need beside their executables is installed from here, except the robot
# description, which core/robot installs next to the copy it compiles in.

# One home for the release's facts besides the version (top-level project()).
set(ZMP_RELEASE_DATE "2026-12-17")
set(ZMP_RELEASE_DATE_RFC2822 "Thu, 17 Dec 2026 00:00:00 +0000")
set(ZMP_PACKAGE_MAINTAINER "ZMP Console developers <zmp-console@zmpconsole.org>" CACHE STRING
  "The Debian package's Maintainer (name <address>)")
set(ZMP_APPSTREAM_ID "org.zmpconsole.ZmpConsole")

set(doc_dir "share/doc/zmp-console")
set(gen "${CMAKE_CURRENT_BINARY_DIR}")

# The programs the package carries: the three always, zmp-avr-board (the AVR firmware in
# simavr, docs/avr.md) when this build has it (avr-gcc and libsimavr found). One list for the
# man pages, the metainfo's <provides> and what scripts/package builds.
set(packaged_programs zmp-console zmpctl zmp-robot-sim)
set(man_entries
  "zmp-console|operator console for the ZMP balance of a biped robot"
  "zmpctl|ZMP Console's core on the command line: references, estimation, SVR, walks, sessions"
  "zmp-robot-sim|the simulated biped robot on a pseudo-terminal or a TCP port")
if(TARGET zmp-avr-board)
  list(APPEND packaged_programs zmp-avr-board)
  list(APPEND man_entries
    "zmp-avr-board|the robot's AVR firmware in simavr with the simulated robot, on a pseudo-terminal")
endif()
set(metainfo_binaries "")
set(see_also "")
foreach(program IN LISTS packaged_programs)
  list(APPEND metainfo_binaries "<binary>${program}</binary>")
  list(APPEND see_also ".BR ${program} (1)")
endforeach()
list(JOIN metainfo_binaries "\n    " ZMP_METAINFO_BINARIES)
list(JOIN see_also ",\n" ZMP_MAN_SEE_ALSO)
string(APPEND ZMP_MAN_SEE_ALSO ".")
# The AVR firmware's line in the man pages' FILES, only where the package carries it.
set(ZMP_MAN_AVR_FILES "")
if(TARGET zmp_avr_firmware)
  set(ZMP_MAN_AVR_FILES ".TP\n.I /usr/share/zmp-console/avr/zmp-avr-firmware.elf\n\
The robot's firmware built for its AVR (ATmega), which zmp-avr-board runs in simavr.\n")
endif()
configure_file(man/common.h2m.in "${gen}/man/common.h2m" @ONLY)

# Desktop entry, icon, AppStream metainfo.
install(FILES zmp-console.desktop DESTINATION share/applications)
install(FILES "${PROJECT_SOURCE_DIR}/resources/icons/zmp-console.svg"
  DESTINATION share/icons/hicolor/scalable/apps)
configure_file(zmp-console.metainfo.xml "${gen}/${ZMP_APPSTREAM_ID}.metainfo.xml" @ONLY)
install(FILES "${gen}/${ZMP_APPSTREAM_ID}.metainfo.xml" DESTINATION share/metainfo)

# Resource files the programs find through resources::ResourceLocator
# (<bin>/../share/zmp-console).
install(FILES
    "${PROJECT_SOURCE_DIR}/resources/control/default-svr.model"
    "${PROJECT_SOURCE_DIR}/resources/control/default-svr.model.scale"
    "${PROJECT_SOURCE_DIR}/resources/control/default-svr.model.meta"
    "${PROJECT_SOURCE_DIR}/resources/control/default-svr-training.csv"
  DESTINATION share/zmp-console/control)
install(FILES "${PROJECT_SOURCE_DIR}/resources/gait/human-like-cycle.csv"
  DESTINATION share/zmp-console/gait)
# The user guide that Help > User guide shows (app/console/UserGuideLocation), with its images.
install(FILES "${PROJECT_SOURCE_DIR}/docs/user-guide.md" DESTINATION share/zmp-console/doc)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/docs/images/" DESTINATION share/zmp-console/doc/images
  FILES_MATCHING PATTERN "*.png")

# lintian's tags on the AVR firmware's ELF, overridden with why (the file says), only where the
# package carries the firmware (firmware/CMakeLists.txt installs it).
if(TARGET zmp_avr_firmware)
  install(FILES lintian-overrides DESTINATION share/lintian/overrides RENAME zmp-console)
endif()

# Debian's copyright and changelog (gzip -9n: no name, no time stamp, as lintian wants).
install(FILES copyright DESTINATION "${doc_dir}")
configure_file(changelog.in "${gen}/doc/changelog" @ONLY)
add_custom_command(OUTPUT "${gen}/changelog.gz"
  COMMAND "${CMAKE_COMMAND}" -E copy "${gen}/doc/changelog" "${gen}/changelog"
  COMMAND gzip -9nf "${gen}/changelog"
  DEPENDS "${gen}/doc/changelog" VERBATIM)
add_custom_target(zmp_package_changelog ALL DEPENDS "${gen}/changelog.gz")
install(FILES "${gen}/changelog.gz" DESTINATION "${doc_dir}")

# The desktop entry and the metainfo checked by their own validators, in every test run.
find_program(ZMP_APPSTREAMCLI appstreamcli)
find_program(ZMP_DESKTOP_FILE_VALIDATE desktop-file-validate)
if(ZMP_BUILD_TESTS AND ZMP_APPSTREAMCLI)
  add_test(NAME tst_package_metainfo
    COMMAND "${ZMP_APPSTREAMCLI}" validate --no-net "${gen}/${ZMP_APPSTREAM_ID}.metainfo.xml")
  set_tests_properties(tst_package_metainfo PROPERTIES LABELS unit)
endif()
if(ZMP_BUILD_TESTS AND ZMP_DESKTOP_FILE_VALIDATE)
  add_test(NAME tst_package_desktop_entry
    COMMAND "${ZMP_DESKTOP_FILE_VALIDATE}" "${CMAKE_CURRENT_SOURCE_DIR}/zmp-console.desktop")
  set_tests_properties(tst_package_desktop_entry PROPERTIES LABELS unit)
endif()

# Man pages, made from each program's own --help and --version at build time (help2man), so
# they cannot drift from the programs. Without help2man there are none (scripts/setup installs
# it; scripts/package insists on it).
find_program(ZMP_HELP2MAN help2man)
if(ZMP_HELP2MAN)
  set(man_pages "")
  foreach(entry ${man_entries})
    string(REPLACE "|" ";" entry "${entry}")
    list(GET entry 0 program)
    list(GET entry 1 summary)
    set(page "${gen}/man/${program}.1")
    add_custom_command(OUTPUT "${page}.gz"
      COMMAND "${CMAKE_COMMAND}" -E make_directory "${gen}/man"
      COMMAND "${CMAKE_COMMAND}" -E env QT_QPA_PLATFORM=offscreen
        "${ZMP_HELP2MAN}" --no-info --section=1 "--name=${summary}"
        "--include=${gen}/man/common.h2m" "--output=${page}"
        "$<TARGET_FILE:${program}>"
      COMMAND gzip -9nf "${page}"
      DEPENDS ${program} "${gen}/man/common.h2m"
      COMMENT "Man page of ${program} from its --help"
      VERBATIM)
    list(APPEND man_pages "${page}.gz")
  endforeach()
  add_custom_target(zmp_man_pages ALL DEPENDS ${man_pages})
  install(FILES ${man_pages} DESTINATION share/man/man1)
else()
  message(STATUS "help2man not found: no man pages (scripts/setup installs it)")
endif()

# Qwt 6.3 for Qt 6 travels inside the package when it is not a Debian package (scripts/setup-qwt
# builds it into the user's cache): a private copy under the soname, where the programs' RUNPATH
# ($ORIGIN/../${ZMP_PRIVATE_LIBDIR}, top-level CMakeLists.txt) finds it.
get_filename_component(qwt_file "${Qwt_LIBRARY}" REALPATH)
set(qwt_private_dirs "")
if(NOT qwt_file MATCHES "^/usr/lib/")
  execute_process(COMMAND readelf -d "${qwt_file}" OUTPUT_VARIABLE qwt_dynamic
    RESULT_VARIABLE qwt_readelf)
  string(REGEX MATCH "Library soname: \\[([^]]+)\\]" qwt_soname_line "${qwt_dynamic}")
  if(NOT qwt_readelf EQUAL 0 OR NOT CMAKE_MATCH_1)
    message(FATAL_ERROR "packaging: cannot read the soname of ${qwt_file} (readelf -d)")
  endif()
  install(FILES "${qwt_file}" DESTINATION "${ZMP_PRIVATE_LIBDIR}" RENAME "${CMAKE_MATCH_1}")
  get_filename_component(qwt_private_dirs "${qwt_file}" DIRECTORY)
endif()

# Everything the package's install rules copy, for scripts/package to build and no more (the
# tests are CI's business): the programs, the AVR firmware when there is one, the man pages
# and the changelog.
add_custom_target(zmp_package_contents)
add_dependencies(zmp_package_contents ${packaged_programs} zmp_package_changelog)
if(TARGET zmp_man_pages)
  add_dependencies(zmp_package_contents zmp_man_pages)
endif()
if(TARGET zmp_avr_firmware)
  add_dependencies(zmp_package_contents zmp_avr_firmware)
endif()

# The package itself.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME zmp-console)
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_CONTACT "${ZMP_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${ZMP_PACKAGE_MAINTAINER}")
# CPack puts the summary on the first line and indents the rest itself: the long text only.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "ZMP Console balances a small biped robot in the sagittal plane over a serial
or wireless-serial link: it plots the zero moment point against its
reference live, lets the operator pick the reference and tune it while the
robot walks, and records every session. zmpctl gives the same core on the
command line; zmp-robot-sim is a MuJoCo simulation of the robot that speaks
the same wire protocol.")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# Depends: every shared library the programs and the private Qwt link, from dpkg-shlibdeps
# (which reads the private Qwt from where it was built); and what is loaded at run time
# without being linked: the xcb platform plugin ships in libqt6gui6 (linked), the SVG icon
# engine in libqt6svg6 (linked through Qwt); fonts are not linked at all.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS "${qwt_private_dirs}")
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core | fonts-freefont-ttf")
include(CPack)
