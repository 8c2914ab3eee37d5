# Tests for field: every shape's field against its closed form, box rules and their
# soundness, quadric matrices, transforms and blends, domain warps and repeats,
# profile CSG and 2D profiles. Fields are evaluated straight
# from the graph (field_eval.hpp), independent of the tape.
add_executable(imp_field_tests
  primitives_test.cpp
  quadrics_test.cpp
  transforms_test.cpp
  blends_test.cpp
  csg_test.cpp
  offsets_test.cpp
  bounds_test.cpp
  warps_test.cpp
  repeats_test.cpp
  profile_csg_test.cpp
  profiles_test.cpp
)
target_link_libraries(imp_field_tests PRIVATE imp_field GTest::gtest_main)
gtest_discover_tests(imp_field_tests)
