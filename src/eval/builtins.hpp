#pragma once
// The standard builtins, assembled once from every module's register function.
//
// To add a group of builtins, write a register function in its own file in
// src/eval (builtins_<group>.cpp), declare it here, call it from default_builtins()
// in builtins.cpp and list the file in CMakeLists.txt.

#include "eval/builtin_registry.hpp"

namespace imp {

// The registry every Interpreter uses unless told otherwise. Built on first use.
const BuiltinRegistry& default_builtins();

// Core builtins (this folder): math on numbers and fields, the fields x, y, z,
// vectors, lists, strings, print and assert.
void register_math_builtins(BuiltinRegistry& registry);
void register_vector_builtins(BuiltinRegistry& registry);
void register_output_builtins(BuiltinRegistry& registry);
void register_list_builtins(BuiltinRegistry& registry);
void register_string_builtins(BuiltinRegistry& registry);

// Shapes and queries, defined in builtins_shapes.cpp and builtins_queries.cpp.
void register_shape_builtins(BuiltinRegistry& registry);
void register_query_builtins(BuiltinRegistry& registry);

// Domain operations and profile CSG (builtins_warps.cpp); 2D profiles, extrude and
// revolve (builtins_profiles.cpp).
void register_warp_builtins(BuiltinRegistry& registry);
void register_profile_builtins(BuiltinRegistry& registry);

}  // namespace imp
