#pragma once
// Which shape of a script a mesh command meshes: the binding --shape NAME, or the
// script's value.

#include <string>

#include "cli/common.hpp"
#include "cli/mesh_request.hpp"

namespace imp::cli {

struct ShapeChoice {
    const Shape* shape = nullptr;   // null: `error` says why
    std::string error;              // "the script's value is a number, not a shape"
    int exit_code = kExitOk;        // a wrong --shape is misuse; no shape is the script's error
};

ShapeChoice choose_shape(const LoadedScript& script, const MeshRequest& request);

}  // namespace imp::cli
