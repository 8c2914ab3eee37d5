# The ground floor: what every stage may use and that knows no stage.
add_library(imp_base
  huge_pages.cpp
  memory_budget.cpp
  text.cpp
)
target_include_directories(imp_base PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(imp_base PUBLIC fmt::fmt)
