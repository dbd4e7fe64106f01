# Benchmarks (Google Benchmark): built into <build>/bench/, run by scripts/bench.
zmp_add_benchmark(bench_sim SOURCES bench_sim.cpp LIBS zmp_sim)
