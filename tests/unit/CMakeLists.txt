# Unit tests: one suite per core folder, no processes, no devices.
zmp_add_test(tst_link_codec SOURCES tst_LinkCodec.cpp LABEL unit LIBS zmp_link_codec)
