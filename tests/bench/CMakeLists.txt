# Benchmarks (Google Benchmark): built into <build>/bench/, run by scripts/bench.
zmp_add_benchmark(bench_recorder SOURCES bench_recorder.cpp LIBS zmp_session Qt6::Core)
