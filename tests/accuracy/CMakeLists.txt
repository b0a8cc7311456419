# Accuracy presets keep their documented error on the short reference case (issue 7).
sinkhole_add_test(accuracy_presets SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_presets.cpp LABELS unit no_asan TIMEOUT 120)
target_include_directories(test_accuracy_presets PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks/accuracy_cost)
# The reference case's chaos floor as an ensemble, against the presets' bounds.
sinkhole_add_test(accuracy_chaos SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/validation_chaos.cpp LABELS validation TIMEOUT 600)
target_include_directories(test_accuracy_chaos PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks/accuracy_cost)
