# The decoder's libFuzzer target: a project of its own, configured by scripts/fuzz with clang.
# Under another compiler it is skipped (libFuzzer is clang's); the main build replays the seed
# corpus through the same entry point (tests/unit/link/tst_ProtocolFuzzCorpus.cpp).
cmake_minimum_required(VERSION 3.25)
project(ZmpFuzz LANGUAGES C CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
  message(STATUS "fuzz: skipped, libFuzzer needs clang (have ${CMAKE_CXX_COMPILER_ID})")
  return()
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_C_STANDARD 99)
set(root "${CMAKE_CURRENT_SOURCE_DIR}/../..")

add_executable(fuzz_decoder
  fuzz_decoder.cpp
  ${root}/firmware/src/zmp_crc32c.c
  ${root}/firmware/src/zmp_payload.c
  ${root}/firmware/src/zmp_encoder.c
  ${root}/firmware/src/zmp_decoder.c
  ${root}/core/link/WireConversion.cpp
  ${root}/core/link/Decoder.cpp)
target_include_directories(fuzz_decoder PRIVATE "${root}/firmware/include" "${root}/core")
set(sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_compile_options(fuzz_decoder PRIVATE ${sanitizers} -g -O1)
target_link_options(fuzz_decoder PRIVATE ${sanitizers})
