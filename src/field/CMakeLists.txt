add_library(imp_field
  graph.cpp
  bounds.cpp
  field_builders.cpp
  linear_algebra.cpp
  adopt.cpp
  csg.cpp
  primitives.cpp
  quadrics.cpp
  transforms.cpp
  blends.cpp
  offsets.cpp
  custom.cpp
  bounded.cpp
  axis_frame.cpp
  warps.cpp
  repeats.cpp
  copy_pattern.cpp
  profile_csg.cpp
  profiles.cpp
)
target_include_directories(imp_field PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(imp_field PUBLIC imp_base glm::glm)
