# bench_scene: a dry silo stepped through Scene<Dim, Cartesian<Dim>, Gravity, Walls> versus the bare
# dem::System::step(dem::Gravity) on the same packing (the compile-time effects cost nothing).
sinkhole_add_benchmark(bench_scene SOURCES ${CMAKE_CURRENT_LIST_DIR}/scene_step.cpp LIBS benchmark::benchmark_main)
