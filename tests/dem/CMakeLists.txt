# DEM tests: every test_*.cpp joins test_dem (label unit, fast); every validation_*.cpp joins
# test_dem_validation (label validation, long runs).
file(GLOB dem_unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
sinkhole_add_test(dem SOURCES ${dem_unit_sources} LABELS unit TIMEOUT 300)
file(GLOB dem_validation_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation_*.cpp)
if(dem_validation_sources)
  sinkhole_add_test(dem_validation SOURCES ${dem_validation_sources} LABELS validation TIMEOUT 3600)
endif()
