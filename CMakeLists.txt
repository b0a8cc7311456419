cmake_minimum_required(VERSION 3.20)
project(sinkhole VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only DEM-Darcy engine for sand erosion into defective sewer pipes")

string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" SINKHOLE_TOP_LEVEL)
option(SINKHOLE_BUILD_TESTS "Build the doctest suites" ${SINKHOLE_TOP_LEVEL})
option(SINKHOLE_BUILD_EXAMPLES "Build sinkhole-calc, sinkhole-run and the example scenes" ${SINKHOLE_TOP_LEVEL})
option(SINKHOLE_BUILD_BENCHMARKS "Build the Google Benchmark executables" ${SINKHOLE_TOP_LEVEL})
option(SINKHOLE_WERROR "Treat warnings as errors (CI)" OFF)
# A header-only library recompiles its templates in every translation unit; merging each test and
# example target's sources into batches (CMake unity builds) halves the build (docs/architecture.md).
option(SINKHOLE_UNITY_BUILD "Compile each test/example/benchmark target's sources in merged batches" ON)
option(SINKHOLE_NATIVE "Compile examples/benchmarks with -march=native (local runs only; never exported)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.70 REQUIRED)
find_package(OpenMP COMPONENTS CXX)

include(GNUInstallDirs)
add_library(sinkhole INTERFACE)
add_library(sinkhole::sinkhole ALIAS sinkhole)
target_compile_features(sinkhole INTERFACE cxx_std_20)
target_include_directories(sinkhole INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sinkhole INTERFACE Eigen3::Eigen Boost::headers)

# Flags for the project's own executables (not exported with the target).
add_library(sinkhole_project_options INTERFACE)
# -fno-math-errno: results unchanged, but sqrt needs no errno branch, which is what lets the
# contact kernel vectorize (include/sinkhole/dem/contact/linear_batch.hpp; users of the headers
# want it too, with -march=native on an AVX-512 machine).
target_compile_options(sinkhole_project_options INTERFACE -Wall -Wextra -Wpedantic
  -fno-math-errno
  $<$<BOOL:${SINKHOLE_WERROR}>:-Werror> $<$<BOOL:${SINKHOLE_NATIVE}>:-march=native>)
if(OpenMP_CXX_FOUND)
  target_link_libraries(sinkhole_project_options INTERFACE OpenMP::OpenMP_CXX)
endif()

# Install: headers + CMake package config, so find_package(sinkhole) works.
include(CMakePackageConfigHelpers)
install(DIRECTORY include/sinkhole DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS sinkhole EXPORT sinkholeTargets)
install(EXPORT sinkholeTargets NAMESPACE sinkhole::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sinkhole)
configure_package_config_file(cmake/sinkholeConfig.cmake.in
  ${PROJECT_BINARY_DIR}/sinkholeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sinkhole)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sinkholeConfigVersion.cmake
  COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/sinkholeConfig.cmake
              ${PROJECT_BINARY_DIR}/sinkholeConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sinkhole)

if(SINKHOLE_BUILD_TESTS)
  enable_testing()
endif()
set(CMAKE_UNITY_BUILD ${SINKHOLE_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
if(SINKHOLE_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SINKHOLE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(SINKHOLE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
