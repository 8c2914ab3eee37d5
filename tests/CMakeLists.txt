# Unit tests per pipeline stage (GoogleTest), then golden CLI tests and example checks.
include(GoogleTest)
foreach(stage base source scan parse eval field tape query mesh color export app cli golden repl examples viewer install)
  add_subdirectory(${stage})
endforeach()
