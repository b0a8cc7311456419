# accuracy_cost: the measured error-versus-time map of the solver knobs (issue 7).
sinkhole_add_benchmark(accuracy_cost SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
