# accuracy_cost: the measured error-versus-time map of the solver knobs (issue 7).
sinkhole_add_benchmark(accuracy_cost SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
# Smoke test: the quick analytical and Darcy sweeps run and write their CSVs (a few seconds; the DEM
# and coupled rows take minutes: tests/accuracy checks the presets on the short reference case).
if(SINKHOLE_BUILD_TESTS)
  add_test(NAME accuracy_cost_quick COMMAND accuracy_cost --quick --only analytical,darcy --out ${CMAKE_CURRENT_BINARY_DIR}/quick)
  set_tests_properties(accuracy_cost_quick PROPERTIES LABELS unit TIMEOUT 120)
endif()
# the guo-run4 rows (guo_knobs.hpp) use the scene of the coupling validation
target_include_directories(accuracy_cost PRIVATE ${PROJECT_SOURCE_DIR}/tests/coupling)
target_compile_definitions(accuracy_cost PRIVATE SINKHOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
