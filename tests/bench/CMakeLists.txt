# Benchmarks (Google Benchmark): built into <build>/bench/, run by scripts/bench.
