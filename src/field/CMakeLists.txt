add_library(imp_field
  graph.cpp
  bounds.cpp
  csg.cpp
)
target_include_directories(imp_field PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(imp_field PUBLIC glm::glm)
