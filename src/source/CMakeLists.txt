# Source files, spans and diagnostics: what every later stage points into.
add_library(imp_source
  source.cpp
  utf8.cpp
  diagnostic.cpp
  read_file.cpp
  suggest.cpp
)
target_include_directories(imp_source PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(imp_source PUBLIC imp_base fmt::fmt)
