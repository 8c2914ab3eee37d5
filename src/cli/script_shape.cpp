#include "cli/script_shape.hpp"

#include "app/meshable.hpp"

namespace imp::cli {

ShapeChoice choose_shape(const LoadedScript& script, const MeshRequest& request) {
    auto fail = [](int code, std::string message) { return ShapeChoice{std::nullopt, std::move(message), code}; };
    const Interpreter& in = *script.interpreter;
    if (!request.shape_name.empty()) {
        const Value* v = in.lookup(script.result.module, request.shape_name);
        if (!v) return fail(kExitUsage, "the script has no binding `" + request.shape_name + "`");
        Meshable m = meshable(*v);
        if (!m.shape) return fail(kExitUsage, "`" + request.shape_name + "` is " + m.problem);
        return {std::move(m.shape), {}, kExitOk};
    }
    if (!script.result.value)
        return fail(kExitScriptError, "the script has no value to mesh: end it with a shape expression, or "
                                      "name one with --shape NAME");
    Meshable m = meshable(*script.result.value);
    if (!m.shape) return fail(kExitScriptError, "the script's value is " + m.problem);
    return {std::move(m.shape), {}, kExitOk};
}

}  // namespace imp::cli
