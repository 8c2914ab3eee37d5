#include "eval/builtins.hpp"

namespace imp {

const BuiltinRegistry& default_builtins() {
    static const BuiltinRegistry registry = [] {
        BuiltinRegistry r;
        register_math_builtins(r);
        register_vector_builtins(r);
        register_output_builtins(r);
        // Each is compiled in once its file exists (see CMakeLists.txt).
#ifdef IMP_HAVE_SHAPE_BUILTINS
        register_shape_builtins(r);
#endif
#ifdef IMP_HAVE_QUERY_BUILTINS
        register_query_builtins(r);
#endif
        return r;
    }();
    return registry;
}

}  // namespace imp
