#pragma once
// What the command line gives the script a command runs: whether its imports may
// leave its folder, and the -D settings of its parameters.

#include <string>
#include <vector>

namespace imp {

struct ScriptInputs {
    bool allow_any_import = false;       // --allow-any-import
    std::vector<std::string> settings;   // -D NAME=VALUE, as given
};

}  // namespace imp
