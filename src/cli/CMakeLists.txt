# The `imp` command: main.cpp sets up the app, each subcommand has its own file.
add_executable(imp
  main.cpp
  common.cpp
  run.cpp
  check.cpp
  eval.cpp
)
target_link_libraries(imp PRIVATE imp_eval CLI11::CLI11)
target_compile_definitions(imp PRIVATE IMP_VERSION="${PROJECT_VERSION}")
