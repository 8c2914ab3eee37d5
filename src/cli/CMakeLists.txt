# The mesh job (options, box choice, meshing, colour, extras, writing) is a library
# of its own, because both `imp mesh` and the REPL's `:mesh` run it.
add_library(imp_mesh_job
  mesh_request.cpp
  mesh_job.cpp
  scene_extras.cpp
  progress_bar.cpp
)
target_include_directories(imp_mesh_job PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(imp_mesh_job PUBLIC imp_field imp_query imp_mesh imp_export CLI11::CLI11 fmt::fmt TBB::tbb)

# The programs' operator new, which maps large blocks in huge pages.
add_library(imp_large_allocations OBJECT large_allocations.cpp)
target_include_directories(imp_large_allocations PRIVATE ${PROJECT_SOURCE_DIR}/src)

# The `imp` command: main.cpp sets up the app, each subcommand has its own file.
add_executable(imp
  main.cpp
  common.cpp
  run.cpp
  check.cpp
  eval.cpp
  mesh.cpp
  repl.cpp
)
target_link_libraries(imp PRIVATE imp_eval imp_repl imp_mesh_job imp_large_allocations CLI11::CLI11)
target_compile_definitions(imp PRIVATE IMP_VERSION="${PROJECT_VERSION}")
