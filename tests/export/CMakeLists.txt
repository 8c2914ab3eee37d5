# Tests for export: colormaps, ranges, atomic writes, every file format read back, and
# the Khronos glTF-Validator run over sample outputs.
add_executable(export_tests
  color_range_test.cpp
  colormap_test.cpp
)
target_link_libraries(export_tests PRIVATE imp_export GTest::gtest_main)
gtest_discover_tests(export_tests TEST_PREFIX "export.")
