# Malformed scene files for sinkhole-run: scenes/bad/*.toml, one per line of scenes/bad/expected.tsv
# (file, stage, message regex). Each must be refused with exit status 2, one line on stderr
# matching the regex (the key and the problem), nothing on stdout and nothing written (no
# results/). Stage `load` cases are also checked against the loader directly (test_scene_files).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/bad/expected.tsv scene_cases REGEX "^[^#]")
foreach(line IN LISTS scene_cases)
  string(REPLACE "\t" ";" fields "${line}")
  list(GET fields 0 file)
  list(GET fields 2 regex)
  get_filename_component(case ${file} NAME_WE)
  input_case(run_${case} EXE sinkhole-run MESSAGE "${regex}" ARGS <SRC>/scenes/bad/${file})
endforeach()
