# bench_darcy: explicit Eq. B.1 stencil vs a triad, steady solves (multigrid, CG), explicit vs
# steady per coupling interval (issue 4; docs/darcy.md lists the figures and commands).
sinkhole_add_benchmark(bench_darcy SOURCES ${CMAKE_CURRENT_LIST_DIR}/darcy_bench.cpp)
