# benchmarks/peers: sinkhole side by side with LIGGGHTS and LAMMPS (see benchmarks/peers/run).
# sinkhole_peer is the sinkhole driver of the scenes in scenes/*.toml; `run` builds it itself
# (target sinkhole_peer in build/release) when it is missing.
add_executable(sinkhole_peer sinkhole_peer.cpp)
target_link_libraries(sinkhole_peer PRIVATE sinkhole::sinkhole sinkhole_project_options)

# CI check (label unit): the sinkhole side of the script on a tiny S1 case; the JSON line's keys
# and values, and S1's kinetic energy and bed top after 300 steps against LAMMPS's (reference.json).
if(SINKHOLE_BUILD_TESTS)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME peers_sinkhole_s1_tiny_matches_lammps
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/run --engine sinkhole --scene S1
                     --procs 1 --tiny --check --exe $<TARGET_FILE:sinkhole_peer>
                     --out ${CMAKE_CURRENT_BINARY_DIR}/peers_ci)
    set_tests_properties(peers_sinkhole_s1_tiny_matches_lammps PROPERTIES LABELS unit TIMEOUT 300)
  endif()
endif()

# make_s5: writes S5's start state (bench_dem's settled 10,000-grain lattice) as a LAMMPS data file.
add_executable(make_s5 make_s5.cpp)
target_link_libraries(make_s5 PRIVATE sinkhole::sinkhole sinkhole_project_options)
