# export stage: coloured surfaces and their vertex colours, and writing
# glTF/GLB/STL/OBJ/PLY atomically.
add_library(imp_export
  atomic_file.cpp
  interrupt_cleanup.cpp
  export_file.cpp
  gltf_writer.cpp
  meshopt_views.cpp
  obj_writer.cpp
  ply_writer.cpp
  prepared.cpp
  stl_writer.cpp
  surface_colors.cpp
  unit_normals.cpp
  vertex_colors.cpp
)
target_include_directories(imp_export PUBLIC ${PROJECT_SOURCE_DIR}/src)
# Debian's TinyGLTF is a shared library with the implementation (and its json and stb
# dependencies) built in, so no translation unit here defines TINYGLTF_IMPLEMENTATION.
target_link_libraries(imp_export PUBLIC imp_color glm::glm PRIVATE imp_source imp_mesh fmt::fmt TinyGLTF::TinyGLTF TBB::tbb meshoptimizer::meshoptimizer nlohmann_json::nlohmann_json)
target_compile_definitions(imp_export PRIVATE IMP_VERSION="${PROJECT_VERSION}")
