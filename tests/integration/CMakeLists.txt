# Integration tests: real executables, real pseudo-terminals, the real simulator.
zmp_add_test(tst_zmpctl_cli SOURCES tst_ZmpctlCli.cpp LABEL integration LIBS zmp_version)
target_compile_definitions(tst_zmpctl_cli PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>")
add_dependencies(tst_zmpctl_cli zmpctl)
zmp_add_test(tst_svr_cli SOURCES tst_SvrCli.cpp LABEL integration)
target_compile_definitions(tst_svr_cli PRIVATE ZMPCTL_PATH="$<TARGET_FILE:zmpctl>")
add_dependencies(tst_svr_cli zmpctl)
