# Coupling tests: every test_*.cpp joins test_coupling (label unit, a few seconds each); every
# validation_*.cpp joins test_coupling_validation (label validation, long runs).
file(GLOB coupling_unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# Under ASan+UBSan the guo-run4, slot-2d-14T (both laws), slot slice and crown-orifice coupled windows (minutes there) are left out: the
# balance and jet-column cases run the same coupling loop, porosity map, Darcy solve and drag on
# smaller scenes, the Polar grid's solve and porosity map have their own darcy and coupling cases,
# and the Forchheimer law its darcy cases and the static-bed, relative-flux and scene ones.
sinkhole_add_test(coupling SOURCES ${coupling_unit_sources} LABELS unit TIMEOUT 300
                  SANITIZER_SKIP guo_run4_short_coupled_window_keeps_the_grain_ledger
                                 slot_2d_14T_polar_scene_matches_a_uniform_bed_drains_the_reservoir_and_keeps_the_ledger
                                 slot_2d_14T_with_the_forchheimer_law_takes_the_uniform_beds_forchheimer_inflow
                                 orifice_crown_3d_small_block_with_grains_drains_into_the_pipe_through_the_orifice
                                 slot_slice_3d_thin_shallow_slice_loses_grains_through_the_slit_into_the_pipe
                                 orifice_crown_axisym_wedge_scene_matches_a_uniform_bed_and_loses_grains_through_the_orifice_only)
file(GLOB coupling_validation_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation_*.cpp)
if(coupling_validation_sources)
  sinkhole_add_test(coupling_validation SOURCES ${coupling_validation_sources} LABELS validation TIMEOUT 3600)
endif()
# the scene fixtures read committed start states (benchmarks/peers/data) from the source tree
target_compile_definitions(test_coupling PRIVATE SINKHOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET test_coupling_validation)
  target_compile_definitions(test_coupling_validation PRIVATE SINKHOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
