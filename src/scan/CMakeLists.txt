# The scanner: source text to tokens, with newline handling for statement ends.
add_library(imp_scan
  token.cpp
  scanner.cpp
)
target_link_libraries(imp_scan PUBLIC imp_source)
