# The mesh job end to end: a shape in, a file out, read back with tinygltf.
add_executable(cli_tests mesh_job_test.cpp)
target_link_libraries(cli_tests PRIVATE imp_mesh_job TinyGLTF::TinyGLTF GTest::gtest_main)
gtest_discover_tests(cli_tests TEST_PREFIX "cli.")
