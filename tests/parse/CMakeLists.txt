add_executable(parse_tests
  precedence_test.cpp
  parser_test.cpp
  lists_and_let_test.cpp
)
target_link_libraries(parse_tests PRIVATE imp_parse GTest::gtest_main)
gtest_discover_tests(parse_tests)
