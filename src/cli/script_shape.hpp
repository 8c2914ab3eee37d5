#pragma once
// Which shape of a script a mesh command meshes: the binding --shape NAME, or the
// script's value, meshable by the rule of app/meshable.hpp.

#include <optional>
#include <string>

#include "cli/common.hpp"
#include "app/mesh_request.hpp"

namespace imp::cli {

struct ShapeChoice {
    std::optional<Shape> shape;     // none: `error` says why
    std::string error;              // "the script's value is a number, not a shape"
    int exit_code = kExitOk;        // a wrong --shape is misuse; no shape is the script's error
};

ShapeChoice choose_shape(const LoadedScript& script, const MeshRequest& request);

}  // namespace imp::cli
