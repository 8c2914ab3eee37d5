#include "eval/builtins.hpp"

namespace imp {

const BuiltinRegistry& default_builtins() {
    static const BuiltinRegistry registry = [] {
        BuiltinRegistry r;
        register_math_builtins(r);
        register_vector_builtins(r);
        register_output_builtins(r);
        register_list_builtins(r);
        register_string_builtins(r);
        register_shape_builtins(r);
        register_query_builtins(r);
        register_warp_builtins(r);
        register_profile_builtins(r);
        return r;
    }();
    return registry;
}

}  // namespace imp
