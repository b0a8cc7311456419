# Installs the package to a temporary prefix and builds a tiny outside consumer against it
# with find_package(sinkhole REQUIRED); the consumer includes the umbrella header.
add_test(NAME install_and_find_package
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${PROJECT_BINARY_DIR}/install_test
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install_and_find_package PROPERTIES LABELS unit TIMEOUT 900)
