# REPL tests: unit tests of its parts and of piped sessions (GoogleTest), golden
# transcripts of `imp repl` fed from files, and an interactive session under tmux.
add_executable(repl_tests
  session_test.cpp
  commands_test.cpp
  load_test.cpp
  completion_test.cpp
  text_test.cpp
  point_report_test.cpp
)
target_link_libraries(repl_tests PRIVATE imp_repl GTest::gtest_main)
gtest_discover_tests(repl_tests)
