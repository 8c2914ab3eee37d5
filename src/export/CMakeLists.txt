# export stage: colouring by curvature, and writing glTF/GLB/STL/OBJ/PLY atomically.
add_library(imp_export
  atomic_file.cpp
  color_by.cpp
  color_range.cpp
  colormap.cpp
  surface_colors.cpp
)
target_include_directories(imp_export PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(imp_export PUBLIC glm::glm)
