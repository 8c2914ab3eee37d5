add_executable(base_tests
  name_table_test.cpp
  stopwatch_test.cpp
  text_test.cpp
  huge_page_allocator_test.cpp
  huge_page_arena_test.cpp
)
target_link_libraries(base_tests PRIVATE imp_base GTest::gtest_main)
gtest_discover_tests(base_tests TEST_PREFIX "base.")
