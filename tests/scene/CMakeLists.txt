# Scene tests: compile-time effects (a dry scene holds no Darcy state), the scene schema's checks,
# save / restore bit for bit, and a short coupled run.
sinkhole_add_test(scene SOURCES test_scene.cpp LABELS unit TIMEOUT 120)
target_compile_definitions(test_scene PRIVATE SINKHOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
