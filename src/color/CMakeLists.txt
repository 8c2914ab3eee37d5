# What to colour a surface by, the range of values a colormap spans, the colormaps and
# their conversion to linear light, and curvature at mesh vertices (from the query
# library's formulas, on the mesher's tapes).
add_library(imp_color
  color_by.cpp
  color_range.cpp
  colormap.cpp
  linear_light.cpp
  percentiles.cpp
  vertex_curvature.cpp
)
target_include_directories(imp_color PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(imp_color PUBLIC imp_mesh imp_query imp_tape glm::glm PRIVATE imp_source fmt::fmt TBB::tbb)
