# bench_dem: DEM contact + integration step, neighbour rebuild (Google Benchmark).
sinkhole_add_benchmark(bench_dem SOURCES ${CMAKE_CURRENT_LIST_DIR}/dem_step.cpp LIBS benchmark::benchmark_main)
