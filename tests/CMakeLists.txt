# Test executables: one per module folder; ctest labels unit, validation, stability, inputs.
find_package(doctest REQUIRED)

add_library(sinkhole_doctest_main STATIC ${CMAKE_CURRENT_SOURCE_DIR}/doctest_main.cpp)
target_link_libraries(sinkhole_doctest_main PUBLIC doctest::doctest sinkhole::sinkhole sinkhole_project_options)

# sinkhole_add_test(<name> SOURCES a.cpp ... LABELS unit ... [TIMEOUT s] [ARGS ...] [LIBS ...]
#                   [SANITIZER_SKIP case,...])
# Builds the executable test_<name> and registers one ctest test per source file, `<name>.<file>`
# (doctest --source-file; a single-source target is just `<name>`), so that `ctest -j` spreads a
# large suite over the cores and reports each file's time. Test sources include doctest.h only.
# SANITIZER_SKIP: test cases (doctest wildcards) left out of the ASan+UBSan build: long physics
# runs whose code paths shorter cases of the same suite already cover; they run in every other build.
function(sinkhole_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LABELS;ARGS;LIBS;SANITIZER_SKIP" ${ARGN})
  add_executable(test_${name} ${T_SOURCES})
  target_link_libraries(test_${name} PRIVATE sinkhole_doctest_main ${T_LIBS})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  set(args ${T_ARGS})
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    # ASan+UBSan runs are about 12x slower (test_coupling: 18 s release, 225 s under ASan -O1; -Og the same)
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * 15")
    if("validation" IN_LIST T_LABELS OR "no_asan" IN_LIST T_LABELS)
      set_target_properties(test_${name} PROPERTIES EXCLUDE_FROM_ALL ON)  # not run under ASan: not built
    endif()
    if(T_SANITIZER_SKIP)
      list(JOIN T_SANITIZER_SKIP "," skip)
      list(APPEND args --test-case-exclude=${skip})
    endif()
  endif()
  list(LENGTH T_SOURCES n_sources)
  foreach(src IN LISTS T_SOURCES)
    get_filename_component(stem ${src} NAME_WE)
    string(REGEX REPLACE "^(test|validation)_" "" stem ${stem})
    if(n_sources EQUAL 1)
      set(test ${name})
      set(filter)
    else()
      set(test ${name}.${stem})
      get_filename_component(file ${src} NAME)
      set(filter --source-file=*/${file})
    endif()
    add_test(NAME ${test} COMMAND test_${name} ${filter} ${args} WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set_tests_properties(${test} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
  endforeach()
endfunction()

# Each module owns its folder; a folder joins the build when it has a CMakeLists.txt.
foreach(module core calc analytical dem darcy coupling scene io stability inputs accuracy install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
