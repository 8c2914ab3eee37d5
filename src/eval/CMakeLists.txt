# The interpreter: values, scopes, the builtin registry and the builtins. Each group
# of builtins is a file with a register function, called from builtins.cpp.
add_library(imp_eval
  value.cpp
  environment.cpp
  list_builder.cpp
  builtin_registry.cpp
  builtins.cpp
  builtins_math.cpp
  builtins_vectors.cpp
  builtins_output.cpp
  builtins_lists.cpp
  builtins_strings.cpp
  format_text.cpp
  builtins_shapes.cpp
  builtins_queries.cpp
  builtins_warps.cpp
  builtins_profiles.cpp
  shape_args.cpp
  operators.cpp
  parameters.cpp
  import_policy.cpp
  interpreter.cpp
  name_hints.cpp
  session.cpp
  stack.cpp
)
target_link_libraries(imp_eval PUBLIC imp_parse imp_field imp_query fmt::fmt glm::glm)
