find_package(CLI11 REQUIRED)
add_executable(silo_discharge main.cpp)
target_link_libraries(silo_discharge PRIVATE sinkhole_example_options CLI11::CLI11)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set_target_properties(silo_discharge PROPERTIES EXCLUDE_FROM_ALL ON)  # no test runs it under ASan
endif()
