# The interpreter: values, scopes, the builtin registry and the core builtins.
add_library(imp_eval
  value.cpp
  environment.cpp
  builtin_registry.cpp
  builtins.cpp
  builtins_math.cpp
  builtins_vectors.cpp
  builtins_output.cpp
  operators.cpp
  interpreter.cpp
  session.cpp
  stack.cpp
)
target_link_libraries(imp_eval PUBLIC imp_parse imp_field fmt::fmt glm::glm)

# Shape and query builtins live in their own files, written as those stages are
# built; each is compiled in (and registered) once it exists. CONFIGURE_DEPENDS
# re-runs this check when such a file appears.
file(GLOB imp_eval_optional CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/builtins_shapes.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/builtins_queries.cpp)
foreach(file IN LISTS imp_eval_optional)
  target_sources(imp_eval PRIVATE ${file})
  if(file MATCHES "builtins_shapes.cpp$")
    target_compile_definitions(imp_eval PRIVATE IMP_HAVE_SHAPE_BUILTINS)
  else()
    target_compile_definitions(imp_eval PRIVATE IMP_HAVE_QUERY_BUILTINS)
    target_link_libraries(imp_eval PUBLIC imp_query)
  endif()
endforeach()
