# The mesh job (src/app) end to end: a shape in, a file out, read back with tinygltf;
# its limits, mesh quality, stored curvature and the thread limit.
add_executable(imp_app_tests mesh_job_test.cpp mesh_limits_test.cpp mesh_quality_test.cpp stored_curvature_test.cpp thread_limit_test.cpp)
target_link_libraries(imp_app_tests PRIVATE imp_app imp_eval TinyGLTF::TinyGLTF TBB::tbb GTest::gtest_main)
target_compile_definitions(imp_app_tests PRIVATE IMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(imp_app_tests TEST_PREFIX "app.")
