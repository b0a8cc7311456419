# Header hygiene: the hot-kernel umbrellas must not pull in the heavy headers (Boost.Units,
# toml11) that only the edges (formulas, scene files) need. Runs the preprocessor's dependency
# listing (-M) on each header and fails naming the header and the heavy include it reached.
# Usage: cmake -DCXX=... -DINCLUDE_DIRS="a;b" -DSOURCE_DIR=... -P header_hygiene.cmake
set(light
  core/error.hpp core/vec.hpp core/constants.hpp core/unit_string.hpp core/coordinates.hpp
  dem.hpp dem/packing.hpp darcy.hpp coupling.hpp
  io.hpp io/checkpoint.hpp io/csv.hpp io/vtk.hpp io/lammps_data.hpp)
set(flags -std=c++20 -M)
foreach(dir ${INCLUDE_DIRS})
  list(APPEND flags -I${dir})
endforeach()
set(failures "")
foreach(h ${light})
  execute_process(COMMAND ${CXX} ${flags} -x c++ ${SOURCE_DIR}/include/sinkhole/${h}
                  OUTPUT_VARIABLE deps ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    string(APPEND failures "  ${h}: does not preprocess on its own: ${err}\n")
    continue()
  endif()
  foreach(heavy "boost/units/" "toml.hpp" "toml11/" "CLI/")
    string(FIND "${deps}" "${heavy}" at)
    if(NOT at EQUAL -1)
      string(APPEND failures "  ${h}: includes ${heavy} (keep it out of hot-kernel headers)\n")
    endif()
  endforeach()
endforeach()
if(failures)
  message(FATAL_ERROR "header hygiene:\n${failures}")
endif()
list(LENGTH light n)
message(STATUS "header hygiene: ${n} light headers free of Boost.Units, toml11 and CLI11")
