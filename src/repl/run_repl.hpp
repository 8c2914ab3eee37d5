#pragma once
// `imp repl [FILE]`: loads FILE, then reads inputs from a terminal (with libedit)
// or, when standard input is not a terminal, plain lines with no prompt.

#include <optional>
#include <string>

#include "repl/repl.hpp"

namespace imp {

struct ReplLaunch {
    std::optional<std::string> file;   // a script to load first
    MeshCommand mesh;                  // what :mesh runs
    std::string greeting;              // shown on a terminal
    DiagnosticStyle diagnostics;       // how errors are drawn on standard error
    bool allow_any_import = false;     // --allow-any-import
};

// The exit status: 0 at the end of input or :quit; 2 when FILE cannot be read.
int run_repl(const ReplLaunch& launch);

}  // namespace imp
