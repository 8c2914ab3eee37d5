# mesh stage: pruning the grid to bricks, their values and schedule, marching cubes and
# dual contouring over them, welding, seams, snapping, mesh topology checks, exact
# triangle contacts, and copies of a mesh placed by rigid maps.
add_library(imp_mesh
  area_normals.cpp
  case_table.cpp
  mesh_field.cpp
  refine.cpp
  prune.cpp
  brick_values.cpp
  schedule.cpp
  brick_polygons.cpp
  marching_cubes.cpp
  dual_cases.cpp
  dual_contouring.cpp
  dual_fit.cpp
  dual_borrow.cpp
  dual_settle.cpp
  dual_creases.cpp
  dual_merge.cpp
  dual_seams.cpp
  dual_untangle.cpp
  vertex_tapes.cpp
  weld.cpp
  snap.cpp
  mesher.cpp
  topology.cpp
  closest_pair.cpp
  deviation.cpp
  qef.cpp
  corner_table.cpp collapse_rules.cpp collapse_samples.cpp simplify.cpp
  triangle_contact.cpp
  placed_copies.cpp
)
target_include_directories(imp_mesh PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(imp_mesh PUBLIC imp_tape imp_field glm::glm TBB::tbb PRIVATE Eigen3::Eigen imp_gmp)
