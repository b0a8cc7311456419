# The README's ten-line example: it must build against the package and print sane numbers.
add_executable(readme_example main.cpp)
target_link_libraries(readme_example PRIVATE sinkhole_example_options)
if(SINKHOLE_BUILD_TESTS)
  add_test(NAME readme_example COMMAND readme_example)
  # q_s/q_w = 0.18 ln(20 mm / 0.96 mm) = 0.5466 (Eq. 4.1); k and Q_w must print as typed quantities.
  set_tests_properties(readme_example PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "k = [0-9.e-]+ m s\\^-1, Q_w = [0-9.e-]+ m\\^3 s\\^-1, q_s/q_w = 0\\.546")
endif()
