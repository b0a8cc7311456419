# Test executables: one per module folder; ctest labels unit, validation, stability, inputs.
find_package(doctest REQUIRED)

add_library(sinkhole_doctest_main STATIC ${CMAKE_CURRENT_SOURCE_DIR}/doctest_main.cpp)
target_link_libraries(sinkhole_doctest_main PUBLIC doctest::doctest sinkhole::sinkhole sinkhole_project_options)

# sinkhole_add_test(<name> SOURCES a.cpp ... LABELS unit ... [TIMEOUT s] [ARGS ...])
# Registers the executable test_<name> as one ctest test. Test sources include doctest.h only.
function(sinkhole_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LABELS;ARGS;LIBS" ${ARGN})
  add_executable(test_${name} ${T_SOURCES})
  target_link_libraries(test_${name} PRIVATE sinkhole_doctest_main ${T_LIBS})
  add_test(NAME ${name} COMMAND test_${name} ${T_ARGS} WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    # ASan+UBSan runs are about 12x slower (test_coupling: 18 s release, 225 s under ASan -O1)
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * 15")
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
endfunction()

# Each module owns its folder; a folder joins the build when it has a CMakeLists.txt.
foreach(module core calc analytical dem darcy coupling scene io stability inputs accuracy install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
