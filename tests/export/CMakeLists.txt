# Tests for export: colormaps, ranges, atomic writes, every file format read back, and
# the Khronos glTF-Validator run over sample outputs.
add_library(imp_export_test_support STATIC sample_meshes.cpp)
target_link_libraries(imp_export_test_support PUBLIC imp_export glm::glm)

add_executable(export_tests
  atomic_file_test.cpp
  color_range_test.cpp
  colormap_test.cpp
  export_file_test.cpp
  gltf_test.cpp
  mesh_formats_test.cpp
)
target_link_libraries(export_tests PRIVATE imp_export_test_support imp_export TinyGLTF::TinyGLTF
  GTest::gtest_main)
gtest_discover_tests(export_tests TEST_PREFIX "export.")
