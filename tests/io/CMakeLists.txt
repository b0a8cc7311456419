file(GLOB io_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
sinkhole_add_test(io SOURCES ${io_tests} LABELS unit)
