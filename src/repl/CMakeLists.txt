# The interactive REPL: line readers (libedit for terminals, plain for pipes), Tab
# completion, the command table, :help and :at, and the session loop behind `imp repl`.
add_library(imp_repl
  history_file.cpp
  stream_line_reader.cpp
  edit_line_reader.cpp
  words.cpp
  commands.cpp
  completion.cpp
  help.cpp
  point_report.cpp
  repl.cpp
  run_repl.cpp
  interrupt.cpp
)
target_include_directories(imp_repl PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(imp_repl PUBLIC imp_eval imp_query imp_app PRIVATE imp_libedit)
