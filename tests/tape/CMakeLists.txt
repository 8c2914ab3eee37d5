# Tests for tape: compilation, slot reuse, every evaluator against the others and
# against closed forms, and per-box simplification.
add_executable(imp_tape_tests
  compile_test.cpp
  evaluator_suite_test.cpp
  point_test.cpp
  batch_test.cpp
  batch_gradient_test.cpp
  batch_jet_test.cpp
  jet_test.cpp
  branch_jet_test.cpp
  interval_test.cpp
  simplify_test.cpp
  simplification_cache_test.cpp
  lane_math_test.cpp
)
target_link_libraries(imp_tape_tests PRIVATE imp_tape GTest::gtest_main Threads::Threads)
gtest_discover_tests(imp_tape_tests)
