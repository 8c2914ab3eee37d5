# The mesh job end to end: a shape in, a file out, read back with tinygltf.
add_executable(cli_tests mesh_job_test.cpp mesh_limits_test.cpp mesh_quality_test.cpp stored_curvature_test.cpp thread_limit_test.cpp)
target_link_libraries(cli_tests PRIVATE imp_app imp_eval TinyGLTF::TinyGLTF TBB::tbb GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE IMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(cli_tests TEST_PREFIX "cli.")

# imp mesh against a full disk, read-only files, signals and concurrent runs, and
# every command against a standard output that cannot be written.
add_test(NAME cli.write_faults COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/write_faults.sh $<TARGET_FILE:imp>)
set_tests_properties(cli.write_faults PROPERTIES TIMEOUT 300)

# Which files `import` may read: the script's folder tree, $IMP_PATH, regular files.
add_test(NAME cli.import_rules COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/import_rules.sh $<TARGET_FILE:imp>)

# The file watcher on a scratch folder.
add_executable(watch_tests file_watcher_test.cpp)
target_link_libraries(watch_tests PRIVATE imp_watch GTest::gtest_main)
gtest_discover_tests(watch_tests TEST_PREFIX "cli.")

# imp mesh --watch, run in the background on a temporary script.
if(TARGET imp)
  add_test(NAME cli.mesh_watch COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mesh_watch.sh $<TARGET_FILE:imp>)
  set_tests_properties(cli.mesh_watch PROPERTIES TIMEOUT 120)
endif()
