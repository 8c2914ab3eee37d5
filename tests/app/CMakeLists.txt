# The mesh job (src/app) end to end: a shape in, a file out, read back with tinygltf;
# its limits, mesh quality, untangled dual meshes (the exact self-intersection check of
# tests/mesh), stored curvature, the thread limit and copies placed.
add_executable(imp_app_tests mesh_job_test.cpp mesh_limits_test.cpp mesh_quality_test.cpp untangled_mesh_test.cpp
  stored_curvature_test.cpp thread_limit_test.cpp placed_copies_test.cpp ${PROJECT_SOURCE_DIR}/tests/mesh/self_intersection.cpp)
target_include_directories(imp_app_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/mesh)
target_link_libraries(imp_app_tests PRIVATE imp_app imp_eval TinyGLTF::TinyGLTF TBB::tbb GTest::gtest_main)
target_compile_definitions(imp_app_tests PRIVATE IMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(imp_app_tests TEST_PREFIX "app.")
