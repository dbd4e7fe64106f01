# Packaging: a Debian package of the console and zmpctl (cpack -G DEB in a build folder).
install(FILES zmp-console.desktop DESTINATION share/applications)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME zmp-console)
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_CONTACT "ZMP Console developers")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
include(CPack)
