# The parser: tokens to an AST, with error recovery; and the AST printer.
add_library(imp_parse
  ast.cpp
  parser.cpp
  ast_printer.cpp
)
target_link_libraries(imp_parse PUBLIC imp_scan)
