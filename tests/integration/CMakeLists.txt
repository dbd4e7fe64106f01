# Integration tests: real executables, real pseudo-terminals, the real simulator.
zmp_add_test(tst_zmpctl_cli SOURCES tst_ZmpctlCli.cpp LABEL integration LIBS zmp_version)
target_compile_definitions(tst_zmpctl_cli PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>")
add_dependencies(tst_zmpctl_cli zmpctl)
zmp_add_test(tst_pty_link SOURCES tst_PtyLink.cpp LABEL integration LIBS zmp_link TIMEOUT 120)
target_include_directories(tst_pty_link PRIVATE "${PROJECT_SOURCE_DIR}/tests/unit")
zmp_add_test(tst_tcp_link SOURCES tst_TcpLink.cpp LABEL integration LIBS zmp_link)
target_include_directories(tst_tcp_link PRIVATE "${PROJECT_SOURCE_DIR}/tests/unit")
