# bench_coupling: one coupled step of guo-run4 broken into DEM, porosity map, Darcy solve, drag,
# with the projected wall time for 3.0 s simulated (docs/validation.md).
sinkhole_add_benchmark(bench_coupling SOURCES ${CMAKE_CURRENT_LIST_DIR}/coupling_step.cpp LIBS benchmark::benchmark_main)
target_include_directories(bench_coupling PRIVATE ${PROJECT_SOURCE_DIR}/tests/coupling)
target_compile_definitions(bench_coupling PRIVATE SINKHOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
