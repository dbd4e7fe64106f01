# Benchmarks (Google Benchmark): built into <build>/bench/, run by scripts/bench.
zmp_add_benchmark(bench_svr SOURCES bench_svr.cpp LIBS zmp_control LibSVM::LibSVM Eigen3::Eigen)
