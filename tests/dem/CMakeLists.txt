# DEM tests: every test_*.cpp joins test_dem (label unit, fast); every validation_*.cpp joins
# test_dem_validation (label validation, long runs).
file(GLOB dem_unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# Under ASan+UBSan the 3D Beverloo silo (83 s there) is left out: the 2D-slot / 3D-jam silo case
# runs the same orifice, erosion and neighbour code.
sinkhole_add_test(dem SOURCES ${dem_unit_sources} LABELS unit TIMEOUT 300
                  SANITIZER_SKIP silo_3d_orifice_rate_is_of_beverloo_magnitude)
file(GLOB dem_validation_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation_*.cpp)
if(dem_validation_sources)
  sinkhole_add_test(dem_validation SOURCES ${dem_validation_sources} LABELS validation TIMEOUT 3600)
endif()
