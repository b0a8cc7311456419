# DEM tests: every test_*.cpp joins test_dem (label unit, fast); every validation_*.cpp joins
# test_dem_validation (label validation, long runs).
file(GLOB dem_unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# Under ASan+UBSan these long cases are left out (minutes there; they run in every other build):
# the 3D Beverloo silo (the 2D-slot / 3D-jam silo case runs the same orifice, erosion and neighbour
# code), the poured heap (test_rolling.cpp runs both rolling laws on a slope) and the two small-pack
# energy cases (the pair cases run the same integrator, the settled column the same many contacts).
sinkhole_add_test(dem SOURCES ${dem_unit_sources} LABELS unit TIMEOUT 300
                  SANITIZER_SKIP silo_3d_orifice_rate_is_of_beverloo_magnitude
                                 small_poured_heap_with_epsd_rolling_stands_near_36_deg
                                 undamped_small_pack_energy_error_shrinks_as_dt_squared_with_plain_verlet
                                 with_the_edge_correction_a_small_pack_stays_below_1e-3_at_the_default_step)
file(GLOB dem_validation_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation_*.cpp)
if(dem_validation_sources)
  sinkhole_add_test(dem_validation SOURCES ${dem_validation_sources} LABELS validation TIMEOUT 3600)
endif()
# The linear law's batch kernel must be SIMD code in every optimized GCC x86-64 build, where
# System uses it (docs/dem.md, "The SSE2 kernel had stopped vectorizing": a change to its loop
# once left the default build's kernel scalar while GCC still reported the loop vectorized).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64"
   AND CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  find_program(SINKHOLE_OBJDUMP objdump)
  if(SINKHOLE_OBJDUMP)
    add_test(NAME dem.kernel_is_simd
             COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-kernel-simd ${SINKHOLE_OBJDUMP} $<TARGET_FILE:test_dem>)
    set_tests_properties(dem.kernel_is_simd PROPERTIES LABELS unit)
  endif()
endif()
