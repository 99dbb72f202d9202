add_executable(gazelab_bench bench_sim.cpp bench_vision.cpp)
target_link_libraries(gazelab_bench PRIVATE gazelab_batch gazelab_tools benchmark::benchmark)
