#pragma once
// The REPL: a session of statements and expressions over one interpreter, plus the
// commands of commands.hpp. It reads from any LineReader (a terminal through
// libedit, or a pipe), so the same loop runs interactively and in golden tests.
//
// Each input runs in the session's one scope. An expression prints its value as
// `imp eval` does (nil, what print() returns, prints nothing); a binding prints
// nothing; an input that fails prints its errors and leaves the session as it was.

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "eval/interpreter.hpp"
#include "eval/session.hpp"
#include "repl/completion.hpp"
#include "repl/line_reader.hpp"

namespace imp {

// What :mesh runs: mesh `shape` with the words after :mesh's shape (OUT [options]),
// parsed exactly as `imp mesh` parses its own. Returns an exit status (0: written).
using MeshCommand = std::function<int(const Shape& shape, const std::vector<std::string>& arguments,
                                      std::ostream& out, std::ostream& err)>;

struct ReplOptions {
    std::ostream* out = nullptr;   // values and tables; null: std::cout
    std::ostream* err = nullptr;   // errors; null: std::cerr
    MeshCommand mesh;              // unset: :mesh reports that meshing is not available
    std::string greeting;          // printed when the reader is interactive
    DiagnosticStyle diagnostics;   // how errors and warnings are drawn on `err`
    ImportPolicy imports;          // which files `import` and :load's imports may read
};

inline constexpr std::string_view kPrompt = "imp> ";
inline constexpr std::string_view kContinuationPrompt = "...> ";

class Repl {
public:
    explicit Repl(ReplOptions options = {});
    ~Repl();
    Repl(const Repl&) = delete;
    Repl& operator=(const Repl&) = delete;

    // Runs a script and adds its bindings to the session (imp repl FILE, :load).
    // Loading a script already loaded reloads the session. False (errors printed)
    // when it could not be read or failed; the session is then unchanged.
    bool load(const std::string& path);
    // Runs the session's scripts again from their files, in a fresh scope, then the
    // inputs typed since that made bindings, in order (any that fail now are dropped,
    // with their errors shown). If a script fails, the session is kept as it was.
    bool reload();

    // Reads and runs inputs until :quit or the end of input; returns the exit status:
    // 1 if an input failed and the inputs came from a pipe or file, else 0 (at a
    // terminal, errors are part of a session).
    int run(LineReader& reader);

    // One whole input, as `run` would handle it (a command line, or statements).
    // Returns false for :quit. Incomplete statements are reported as errors.
    bool handle(std::string_view input);

    // What Tab offers for the text before the cursor.
    Completion complete(std::string_view before_cursor) const;

    Interpreter& interpreter() const;
    ModuleId module() const;

private:
    struct State;
    struct Replay {
        bool is_load;
        std::string text;   // a script's path, or an input that made bindings
    };
    enum class Submitted { Done, Incomplete };

    // A fresh session that has run the scripts and inputs of replay_ again.
    struct Rebuilt {
        struct Dropped {
            std::string text;
            std::vector<Diagnostic> errors;
        };
        std::unique_ptr<State> state;   // none: a script failed (its errors are shown)
        std::vector<Replay> kept;
        std::vector<Dropped> dropped;   // inputs that fail now
    };

    std::unique_ptr<State> make_state() const;
    Rebuilt rebuild();
    void report_dropped(const Rebuilt& rebuilt) const;
    Submitted submit(const std::string& text, bool at_end);
    Submitted submit_unguarded(const std::string& text, bool at_end);
    bool import_script(State& state, const std::string& path);
    bool run_command(std::string_view line);
    void print_errors(const std::vector<Diagnostic>& errors) const;   // or warnings
    void error(std::string_view message) const;
    int exit_status(const LineReader& reader) const;

    // The command handlers, one for each CommandId (kHandlers in repl.cpp). Each takes
    // the words after the command; false ends the session.
    using Handler = bool (Repl::*)(std::string_view arguments);
    static const Handler kHandlers[];
    bool command_help(std::string_view topic);
    bool command_load(std::string_view arguments);
    bool command_reload(std::string_view);
    bool command_list(std::string_view);
    bool command_ast(std::string_view text);
    bool command_at(std::string_view arguments);
    bool command_mesh(std::string_view arguments);
    bool command_quit(std::string_view);
    // The shape (or field, as a shape) an expression typed after a command gives.
    std::optional<Shape> shape_of(std::string_view expression, std::string_view command);

    ReplOptions options_;
    std::ostream& out_;
    std::ostream& err_;
    std::unique_ptr<State> state_;
    std::vector<Replay> replay_;
    mutable bool failed_ = false;   // some input failed (its errors were printed)
};

// How a multi-line input is kept in history: joined into one line when no line has a
// comment (the line breaks inside an open bracket carry no meaning), else line by line.
std::vector<std::string> history_entries(const std::vector<std::string>& lines);

}  // namespace imp
