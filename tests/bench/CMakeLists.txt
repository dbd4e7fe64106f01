# Benchmarks (Google Benchmark): built into <build>/bench/, run by scripts/bench.
zmp_add_benchmark(bench_reference SOURCES bench_reference.cpp LIBS zmp_gait Eigen3::Eigen)
zmp_add_benchmark(bench_sensing SOURCES bench_sensing.cpp LIBS zmp_robot zmp_signal)
zmp_add_benchmark(bench_recorder SOURCES bench_recorder.cpp LIBS zmp_session Qt6::Core)
zmp_add_benchmark(bench_replay SOURCES bench_replay.cpp LIBS zmp_session Qt6::Core)
zmp_add_benchmark(bench_sim SOURCES bench_sim.cpp LIBS zmp_sim)
zmp_add_benchmark(bench_decoder SOURCES bench_decoder.cpp LIBS zmp_link_codec)
if(TARGET bench_decoder)
  endif()
zmp_add_benchmark(bench_svr SOURCES bench_svr.cpp LIBS zmp_control LibSVM::LibSVM Eigen3::Eigen)
target_compile_definitions(bench_svr PRIVATE
  ZMP_DEFAULT_SVR_MODEL="${PROJECT_SOURCE_DIR}/resources/control/default-svr.model")
zmp_add_benchmark(bench_svr_train SOURCES bench_svr_train.cpp LIBS zmp_control Eigen3::Eigen)
zmp_add_benchmark(bench_pipeline SOURCES bench_pipeline.cpp LIBS zmp_balance)

zmp_add_benchmark(bench_plots SOURCES bench_plots.cpp LIBS zmp_widgets zmp_sim_transport)
