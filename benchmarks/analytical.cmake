# bench_analytical: time per call of every analytical model (benchmarks/analytical*.cpp).
file(GLOB analytical_bench ${CMAKE_CURRENT_SOURCE_DIR}/analytical*.cpp)
if(analytical_bench)
  sinkhole_add_benchmark(bench_analytical SOURCES ${analytical_bench} LIBS benchmark::benchmark_main)
endif()
