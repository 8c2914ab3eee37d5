# What a command does with a script's shape, apart from the command line that asks for
# it: the mesh request and its options, the mesh job (box choice, meshing, colour,
# extras, writing), and the rule for what can be meshed. `imp mesh`, `imp view` and
# the REPL's `:mesh` all run it.
add_library(imp_app
  mesh_request.cpp
  mesh_job.cpp
  mesh_copies.cpp
  scene_extras.cpp
  progress_bar.cpp
  meshable.cpp
)
target_include_directories(imp_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(imp_app PUBLIC imp_eval imp_field imp_query imp_mesh imp_export CLI11::CLI11 fmt::fmt TBB::tbb)
