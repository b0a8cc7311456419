# Darcy porous-flow grid (issue 4). Each test executable runs in a few seconds.
sinkhole_add_test(darcy_grid SOURCES test_grid.cpp LABELS unit TIMEOUT 60)
sinkhole_add_test(darcy_accuracy SOURCES test_accuracy.cpp LABELS unit TIMEOUT 120)
sinkhole_add_test(darcy_transient SOURCES test_transient.cpp LABELS unit TIMEOUT 120)
sinkhole_add_test(darcy_report SOURCES test_report.cpp LABELS unit TIMEOUT 120)
sinkhole_add_test(darcy_forchheimer SOURCES test_forchheimer.cpp LABELS unit TIMEOUT 120)
