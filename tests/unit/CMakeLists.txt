# Unit tests: one suite per core folder, no processes, no devices.
zmp_add_test(tst_link_codec SOURCES tst_LinkCodec.cpp LABEL unit LIBS zmp_link_codec)
zmp_add_test(tst_link_statistics SOURCES tst_LinkStatistics.cpp LABEL unit LIBS zmp_link)
zmp_add_test(tst_link_in_process SOURCES tst_LinkInProcess.cpp tst_LinkRobotSide.h tst_LinkWorker.h LABEL unit LIBS zmp_link)
zmp_add_test(tst_protocol_reliability SOURCES tst_ProtocolReliability.cpp tst_ProtocolNoise.h LABEL unit LIBS zmp_firmware)
zmp_add_test(tst_protocol_fuzz_corpus SOURCES tst_ProtocolFuzzCorpus.cpp ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_decoder.cpp LABEL unit LIBS zmp_link_codec)
zmp_add_test(tst_link_robot_endpoint SOURCES tst_LinkRobotEndpoint.cpp LABEL unit LIBS zmp_link_codec)
