# One executable for the analytical models: every test_*.cpp in this folder.
file(GLOB analytical_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(analytical_tests)
  sinkhole_add_test(analytical SOURCES ${analytical_tests} LABELS unit)
endif()
