# Bad-input suite (label `inputs`): malformed sinkhole-calc invocations (calc_cases.cmake) and
# malformed scene files for sinkhole-run (run_cases.cmake, scenes/bad/*.toml listed in
# scenes/bad/expected.tsv). Each case must give exit status 2, one line on stderr naming the key
# or flag and the problem, nothing on stdout and nothing written in its fresh working directory
# (no results/). test_scene_files checks the same scene files against the loader directly.

# input_case(<name> EXE <target> MESSAGE <regex> ARGS <args...> [STDOUT_ANY] [KNOWN_BUG "why"]);
# see run_input_case.sh. A KNOWN_BUG case is registered DISABLED (ctest lists it as "Not Run
# (Disabled)") until the code it exposes is fixed; docs/reliability.md lists them.
function(input_case name)
  cmake_parse_arguments(C "STDOUT_ANY" "EXE;MESSAGE;KNOWN_BUG" "ARGS" ${ARGN})
  set(stdout_empty 1)
  if(C_STDOUT_ANY)
    set(stdout_empty 0)
  endif()
  add_test(NAME inputs_${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_input_case.sh ${CMAKE_CURRENT_BINARY_DIR}/work/${name}
                   "${C_MESSAGE}" ${stdout_empty} $<TARGET_FILE:${C_EXE}> ${C_ARGS})
  set_tests_properties(inputs_${name} PROPERTIES LABELS inputs TIMEOUT 150)
  if(C_KNOWN_BUG)
    set_tests_properties(inputs_${name} PROPERTIES DISABLED TRUE)
  endif()
endfunction()

if(TARGET sinkhole-calc)
  include(${CMAKE_CURRENT_SOURCE_DIR}/calc_cases.cmake)
endif()
if(TARGET sinkhole-run)
  include(${CMAKE_CURRENT_SOURCE_DIR}/run_cases.cmake)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/include/sinkhole/scene/schema.hpp)
  sinkhole_add_test(scene_files SOURCES test_scene_files.cpp LABELS inputs TIMEOUT 60)
  target_compile_definitions(test_scene_files PRIVATE SINKHOLE_BAD_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes/bad")
endif()
