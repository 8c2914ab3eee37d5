# Tests for query: exact gradients and curvature against closed forms, the discrete
# operators' convergence, interval-tightened bounds, batch curvature and the cache,
# and the domain operations' and profiles' values, gradients and curvatures.
add_executable(imp_query_tests
  curvature_test.cpp
  crease_curvature_test.cpp
  gradient_test.cpp
  bounds_query_test.cpp
  warps_query_test.cpp
)
target_link_libraries(imp_query_tests PRIVATE imp_query imp_field GTest::gtest_main)
gtest_discover_tests(imp_query_tests)
