find_package(CLI11 REQUIRED)
add_executable(silo_discharge main.cpp)
target_link_libraries(silo_discharge PRIVATE sinkhole_example_options CLI11::CLI11)
