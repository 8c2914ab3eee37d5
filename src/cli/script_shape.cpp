#include "cli/script_shape.hpp"

namespace imp::cli {

ShapeChoice choose_shape(const LoadedScript& script, const MeshRequest& request) {
    auto fail = [](int code, std::string message) { return ShapeChoice{nullptr, std::move(message), code}; };
    const Interpreter& in = *script.interpreter;
    if (!request.shape_name.empty()) {
        const Value* v = in.lookup(script.result.module, request.shape_name);
        if (!v) return fail(kExitUsage, "the script has no binding `" + request.shape_name + "`");
        if (!v->is_shape())
            return fail(kExitUsage, "`" + request.shape_name + "` is a " + std::string(v->type_name()) + ", not a shape");
        return {&v->as_shape(), {}, kExitOk};
    }
    if (!script.result.value)
        return fail(kExitScriptError, "the script has no value to mesh: end it with a shape expression, or "
                                      "name one with --shape NAME");
    if (!script.result.value->is_shape())
        return fail(kExitScriptError,
                    "the script's value is a " + std::string(script.result.value->type_name()) + ", not a shape");
    return {&script.result.value->as_shape(), {}, kExitOk};
}

}  // namespace imp::cli
