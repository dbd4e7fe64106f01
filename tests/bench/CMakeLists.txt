# Benchmarks (Google Benchmark): built into <build>/bench/, run by scripts/bench.
zmp_add_benchmark(bench_decoder SOURCES bench_decoder.cpp LIBS zmp_link_codec)
if(TARGET bench_decoder)
  target_include_directories(bench_decoder PRIVATE "${PROJECT_SOURCE_DIR}/tests/unit")
endif()
