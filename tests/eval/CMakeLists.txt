add_executable(eval_tests
  eval_helpers.cpp
  value_test.cpp
  interpreter_test.cpp
  operators_test.cpp
  builtins_test.cpp
  registry_test.cpp
  imports_test.cpp
  session_test.cpp
  docs_test.cpp
  shape_builtins_test.cpp
  profile_builtins_test.cpp
  limits_test.cpp
  lists_test.cpp
  let_test.cpp
  strings_test.cpp
  query_memo_test.cpp
)
target_link_libraries(eval_tests PRIVATE imp_eval GTest::gtest_main)
target_compile_definitions(eval_tests PRIVATE IMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(eval_tests)
