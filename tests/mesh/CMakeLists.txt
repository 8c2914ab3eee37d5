# Tests for mesh: the case table, the topology checks, the mesher's parts (pruning,
# brick values, the layer schedule, marching cubes), the mesher on shapes built
# straight on the expression graph, and on every domain operation, profile CSG
# operator and profile solid of the shape library, the exact triangle contacts and
# the self-intersection check built on them.
add_executable(imp_mesh_tests
  case_table_test.cpp
  topology_test.cpp
  mesher_test.cpp
  dual_mesher_test.cpp
  area_normals_test.cpp
  weld_test.cpp
  qef_test.cpp
  shape_ops_mesh_test.cpp
  prune_test.cpp
  brick_values_test.cpp
  schedule_test.cpp
  marching_cubes_test.cpp
  self_intersection.cpp
  self_intersection_test.cpp
  triangle_contact_test.cpp
  simplify_test.cpp
)
target_link_libraries(imp_mesh_tests PRIVATE imp_mesh imp_query imp_gmp GTest::gtest_main)
gtest_discover_tests(imp_mesh_tests)
