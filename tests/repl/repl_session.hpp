#pragma once
// Runs a piped REPL session in memory and returns what it printed.

#include <sstream>
#include <string>

#include "repl/repl.hpp"
#include "repl/stream_line_reader.hpp"

namespace imp::test {

struct Transcript {
    std::string out;
    std::string err;
    int status = -1;
};

inline Transcript run_session(Repl& repl, std::ostringstream& out, std::ostringstream& err,
                              const std::string& input) {
    std::istringstream in(input);
    StreamLineReader reader(in);
    Transcript t;
    t.status = repl.run(reader);
    t.out = out.str();
    t.err = err.str();
    return t;
}

// A fresh REPL fed `input`.
inline Transcript run_session(const std::string& input, MeshCommand mesh = {}) {
    std::ostringstream out, err;
    ReplOptions options;
    options.out = &out;
    options.err = &err;
    options.mesh = std::move(mesh);
    Repl repl(options);
    return run_session(repl, out, err, input);
}

}  // namespace imp::test
