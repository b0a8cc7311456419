# Command-line cases for sinkhole-calc. Each *.cmake file here calls
#   calc_case(<name> ARGS <args...> KEYS <json keys...>)        -> exit 0, JSON has every key
#   calc_error(<name> ARGS <args...> MESSAGE <regex>)          -> exit 2, stderr matches, stdout empty
# (ARGS get --json appended for calc_case.)
if(NOT TARGET sinkhole-calc)
  return()
endif()
function(calc_case name)
  cmake_parse_arguments(C "" "" "ARGS;KEYS" ${ARGN})
  string(REPLACE ";" "\\;" args "${C_ARGS}")
  add_test(NAME calc_${name} COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:sinkhole-calc>
           "-DARGS=${C_ARGS};--json" "-DKEYS=${C_KEYS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
  set_tests_properties(calc_${name} PROPERTIES LABELS unit)
endfunction()
function(calc_error name)
  cmake_parse_arguments(C "" "MESSAGE" "ARGS" ${ARGN})
  add_test(NAME calc_error_${name} COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:sinkhole-calc>
           "-DARGS=${C_ARGS}" "-DMESSAGE=${C_MESSAGE}" -DEXPECT_ERROR=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
  set_tests_properties(calc_error_${name} PROPERTIES LABELS inputs)
endfunction()
file(GLOB case_files ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.cmake)
foreach(f ${case_files})
  include(${f})
endforeach()
