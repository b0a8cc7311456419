# Stability suite (label `stability`): deliberately hard cases that must give finite, physical
# results or a clear sinkhole::Error. One executable, test_stability, from every test_*.cpp here;
# docs/reliability.md lists the cases. It is registered twice: the quick cases (label
# `stability`, also run under ASan+UBSan), and the DEM/coupled runs of seconds each (labels
# `stability;no_asan`: the sanitizers make them minutes long; the unit suites cover that code
# under ASan).
file(GLOB stability_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
set(stability_runs "stiff_contacts_*,slot_narrower_*,water_level_falling_*,coupled_run_with_1_and_2_threads_*")
sinkhole_add_test(stability SOURCES ${stability_tests} LABELS stability TIMEOUT 120
                  ARGS --test-case-exclude=${stability_runs})
add_test(NAME stability_runs COMMAND test_stability --test-case=${stability_runs}
         WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
set_tests_properties(stability_runs PROPERTIES LABELS "stability;no_asan" TIMEOUT 180)

# A killed run loses nothing: SIGKILL mid-run, --resume, compare with an uninterrupted run bit
# for bit; and 1 vs 2 threads (kill_resume.sh; needs sinkhole-run).
if(TARGET sinkhole-run)
  add_test(NAME stability_kill_resume
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh $<TARGET_FILE:sinkhole-run>
                   ${CMAKE_CURRENT_BINARY_DIR}/kill_resume_work ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_scene.toml)
  set_tests_properties(stability_kill_resume PROPERTIES LABELS "stability;no_asan" TIMEOUT 600)
  # the same on a pipe scene (the Polar grid's head field and the far-field cells)
  add_test(NAME stability_kill_resume_polar
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh $<TARGET_FILE:sinkhole-run>
                   ${CMAKE_CURRENT_BINARY_DIR}/kill_resume_polar_work ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_polar.toml)
  set_tests_properties(stability_kill_resume_polar PROPERTIES LABELS "stability;no_asan" TIMEOUT 600)
  add_test(NAME stability_kill_resume_wedge
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh $<TARGET_FILE:sinkhole-run>
                   ${CMAKE_CURRENT_BINARY_DIR}/kill_resume_wedge_work ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_wedge.toml 7.84e-4 0.01)
  set_tests_properties(stability_kill_resume_wedge PROPERTIES LABELS "stability;no_asan" TIMEOUT 600)
endif()
