# Example executables. Each folder joins the build when it has a CMakeLists.txt.
add_library(sinkhole_example_options INTERFACE)
target_link_libraries(sinkhole_example_options INTERFACE sinkhole::sinkhole sinkhole_project_options)
file(GLOB example_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${example_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
