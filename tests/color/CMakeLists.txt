# Tests for color: what to colour by, ranges and their percentiles, colormaps, linear
# light, and curvature at mesh vertices.
add_executable(color_tests
  color_range_test.cpp
  colormap_test.cpp
  linear_light_test.cpp
  percentiles_test.cpp
  vertex_curvature_test.cpp
  feature_vertex_test.cpp
)
target_link_libraries(color_tests PRIVATE imp_color imp_mesh imp_query imp_field GTest::gtest_main)
gtest_discover_tests(color_tests TEST_PREFIX "color.")
