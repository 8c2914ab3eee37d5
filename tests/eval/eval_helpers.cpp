#include "eval_helpers.hpp"

namespace imp::testing {

std::string run(const std::string& text) {
    std::ostringstream out;
    Interpreter in({&out});
    RunResult r = in.run_source("t.imp", text);
    if (!r.ok()) return "error: " + r.errors.front().message;
    return r.value ? display_value(*r.value) : "(no value)";
}

std::string eval(const std::string& expr) { return run(expr); }

std::string errors_of(const std::string& text, ErrorMode mode) {
    std::ostringstream out;
    Interpreter in({&out});
    RunResult r = in.run_source("t.imp", text, mode);
    std::ostringstream err;
    in.render(err, r.errors);
    return err.str();
}

std::string output_of(const std::string& text) {
    std::ostringstream out;
    Interpreter in({&out});
    in.run_source("t.imp", text);
    return out.str();
}

}  // namespace imp::testing
