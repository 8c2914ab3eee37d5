# Tests for export: coloured surfaces, atomic writes, every file format read back, and
# the Khronos glTF-Validator run over sample outputs.
add_library(imp_export_test_support STATIC sample_meshes.cpp)
target_link_libraries(imp_export_test_support PUBLIC imp_export glm::glm)

add_executable(export_tests
  atomic_file_test.cpp
  export_file_test.cpp
  feature_export_test.cpp
  gltf_test.cpp
  gltf_compressed_test.cpp
  mesh_formats_test.cpp
  surface_colors_test.cpp
  unit_normals_test.cpp
  value_stream_test.cpp
)
target_link_libraries(export_tests PRIVATE imp_export_test_support imp_export TinyGLTF::TinyGLTF
  TBB::tbb meshoptimizer::meshoptimizer nlohmann_json::nlohmann_json GTest::gtest_main)
gtest_discover_tests(export_tests TEST_PREFIX "export.")

# The validator: one program writes the samples, the script checks them (0 errors and
# 0 warnings). The script exits 77, reported as skipped, when node or the npm packages
# are missing (scripts/bootstrap installs them).
add_executable(export_write_samples write_samples.cpp)
target_link_libraries(export_write_samples PRIVATE imp_export_test_support imp_export)
set(export_samples_dir ${CMAKE_CURRENT_BINARY_DIR}/samples)
add_test(NAME export.write_samples
  COMMAND export_write_samples ${export_samples_dir})
set_tests_properties(export.write_samples PROPERTIES FIXTURES_SETUP export_samples)
add_test(NAME export.gltf_validator
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/validate-gltf ${export_samples_dir})
set_tests_properties(export.gltf_validator PROPERTIES
  FIXTURES_REQUIRED export_samples SKIP_RETURN_CODE 77)
