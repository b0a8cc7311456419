# Stability suite (label `stability`): deliberately hard cases that must give finite, physical
# results or a clear sinkhole::Error. One executable, test_stability, from every test_*.cpp here;
# each case takes seconds at most. docs/reliability.md lists the cases.
file(GLOB stability_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
sinkhole_add_test(stability SOURCES ${stability_tests} LABELS stability TIMEOUT 300)

# Kill-and-resume and thread-count determinism of the coupled runner (needs sinkhole-run).
if(TARGET sinkhole-run)
  add_test(NAME stability_kill_resume
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh $<TARGET_FILE:sinkhole-run>
                   ${CMAKE_CURRENT_BINARY_DIR}/kill_resume_work)
  set_tests_properties(stability_kill_resume PROPERTIES LABELS "stability;no_asan" TIMEOUT 600)
endif()
