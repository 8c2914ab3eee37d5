
# imp mesh against a full disk, read-only files, signals and concurrent runs, and
# every command against a standard output that cannot be written.
add_test(NAME cli.write_faults COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/write_faults.sh $<TARGET_FILE:imp>)
set_tests_properties(cli.write_faults PROPERTIES TIMEOUT 300)

# Which files `import` may read: the script's folder tree, $IMP_PATH, regular files.
add_test(NAME cli.import_rules COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/import_rules.sh $<TARGET_FILE:imp>)

# imp view's server module: loaded by imp view alone, and a clear error without it.
add_test(NAME cli.view_module COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/view_module.sh $<TARGET_FILE:imp>)

# The file watcher on a scratch folder.
add_executable(watch_tests file_watcher_test.cpp)
target_link_libraries(watch_tests PRIVATE imp_watch GTest::gtest_main)
gtest_discover_tests(watch_tests TEST_PREFIX "cli.")

# imp mesh --watch, run in the background on a temporary script.
if(TARGET imp)
  add_test(NAME cli.mesh_watch COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mesh_watch.sh $<TARGET_FILE:imp>)
  set_tests_properties(cli.mesh_watch PROPERTIES TIMEOUT 120)
endif()
