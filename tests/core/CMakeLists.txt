sinkhole_add_test(core_units SOURCES test_units.cpp LABELS unit)

# Compile-fail check: the same source builds without SINKHOLE_COMPILE_FAIL (control) and must
# fail to build with it (a length where a velocity is expected).
add_executable(compile_fail_control compile_fail_length_as_velocity.cpp)
target_link_libraries(compile_fail_control PRIVATE sinkhole::sinkhole)
add_executable(compile_fail_length_as_velocity EXCLUDE_FROM_ALL compile_fail_length_as_velocity.cpp)
target_link_libraries(compile_fail_length_as_velocity PRIVATE sinkhole::sinkhole)
target_compile_definitions(compile_fail_length_as_velocity PRIVATE SINKHOLE_COMPILE_FAIL)
add_test(NAME units_length_as_velocity_does_not_compile
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target compile_fail_length_as_velocity)
set_tests_properties(units_length_as_velocity_does_not_compile PROPERTIES WILL_FAIL TRUE LABELS unit)

# Hot-kernel headers stay free of Boost.Units and toml11 (compile time; see docs/architecture.md).
get_target_property(sinkhole_eigen_dirs Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
add_test(NAME header_hygiene
         COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} "-DINCLUDE_DIRS=${PROJECT_SOURCE_DIR}/include;${sinkhole_eigen_dirs};${Boost_INCLUDE_DIRS}"
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/header_hygiene.cmake)
set_tests_properties(header_hygiene PROPERTIES LABELS unit TIMEOUT 120)
