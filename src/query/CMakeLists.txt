# query stage: point queries (value, gradients, normals, curvature) and field bounds.
add_library(imp_query
  tape_memo.cpp
  point_queries.cpp
  curvature.cpp
  creases.cpp
  tighten_bounds.cpp
)
target_include_directories(imp_query PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(imp_query PUBLIC imp_tape imp_field glm::glm PRIVATE TBB::tbb)
