add_executable(source_tests
  source_test.cpp
  utf8_test.cpp
  diagnostic_test.cpp
  suggest_test.cpp
)
target_link_libraries(source_tests PRIVATE imp_source GTest::gtest_main)
gtest_discover_tests(source_tests)
