#pragma once
// imp mesh --watch: writes the output file again whenever the script or a file it
// imports changes, until SIGINT or SIGTERM.

#include <string>

#include "app/mesh_request.hpp"

namespace imp::cli {

// Returns the exit status: 0 once stopped by a signal, 2 for a script that cannot be
// watched (standard input).
int watch_and_mesh(const std::string& path, const MeshRequest& request);

}  // namespace imp::cli
