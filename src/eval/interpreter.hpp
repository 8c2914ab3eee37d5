#pragma once
// The interpreter: runs parsed scripts, one scope per file, over one expression
// graph shared by every field and shape of the run (so hash-consing shares nodes
// across the whole script and its imports).
//
// Entry points:
//   run_file / run_source   a whole script (imp run, check, mesh)
//   evaluate                one more expression in a file's scope (imp eval)
//   lookup                  a named binding of a file (imp mesh --shape NAME)
//   Session (session.hpp)   statements one at a time, undone when they fail (REPL)
//
// Errors never escape as exceptions: each entry point returns the diagnostics, and
// render() prints them against this interpreter's sources.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "eval/builtin_registry.hpp"
#include "eval/environment.hpp"
#include "eval/name_hints.hpp"
#include "eval/error.hpp"
#include "eval/import_policy.hpp"
#include "eval/list_builder.hpp"
#include "eval/stack.hpp"
#include "eval/parameters.hpp"
#include "eval/value.hpp"
#include "base/memory_budget.hpp"
#include "parse/ast.hpp"
#include "parse/parser.hpp"
#include "query/tape_memo.hpp"
#include "source/diagnostic.hpp"
#include "source/source.hpp"

namespace imp {

inline constexpr std::size_t kDefaultMaxCallDepth = 10000;
// Steps of evaluation (one per expression evaluated) in one run: a runaway recursion
// stops within seconds, while real scripts, which build fields rather than compute
// with numbers, use a tiny part of it.
inline constexpr std::uint64_t kDefaultMaxSteps = 30000000;

struct EvalLimits {
    std::uint64_t max_steps = kDefaultMaxSteps;    // per run (a file, an input of a session)
    std::size_t max_memory = kDefaultMaxMemory;    // bytes that the syntax tree and values may hold
};
// The limits each new interpreter starts with; the command line sets them once, from
// --max-steps, --max-memory and the environment.
EvalLimits& default_eval_limits();

struct InterpreterOptions {
    std::ostream* out = nullptr;                   // where print() writes; null: std::cout
    const BuiltinRegistry* builtins = nullptr;     // null: default_builtins()
    std::size_t max_call_depth = kDefaultMaxCallDepth;
    ImportPolicy imports{};                        // which files `import` may read
    std::uint64_t max_steps = default_eval_limits().max_steps;
    std::size_t max_memory = default_eval_limits().max_memory;
    // Called with each diagnostic of an outermost run as soon as the statement that
    // found it ends, so that `imp check` shows errors while it goes on. The result
    // still holds them all.
    std::function<void(const Diagnostic&)> on_diagnostic{};
    // -D settings for the parameters of the file run (run_file, run_source). Imported
    // files' parameters keep their defaults.
    std::vector<ParameterSetting> parameter_settings{};
};

// After the first runtime error, stop the file (run), or go on with the next
// statement to find more errors (check).
enum class ErrorMode { StopAtFirst, KeepGoing };

struct RunResult {
    ModuleId module = kNoModule;
    std::vector<Diagnostic> errors;
    std::vector<Diagnostic> warnings;   // legal but likely unintended; the run goes on
    std::optional<Value> value;    // the value of the last expression statement, if any
    bool ok() const { return errors.empty(); }
};

struct EvalResult {
    std::optional<Value> value;    // set when ok()
    std::vector<Diagnostic> errors;
    bool incomplete = false;       // the text ended in the middle of an expression
    bool ok() const { return errors.empty(); }
};

// How run_file names a script in messages ("-" is <stdin>), and the folder its
// imports are relative to (standard input's: the working folder).
std::string script_name(const std::string& path);
std::filesystem::path script_folder(const std::string& path);

class Interpreter {
public:
    explicit Interpreter(InterpreterOptions options = {});
    ~Interpreter();
    Interpreter(const Interpreter&) = delete;
    Interpreter& operator=(const Interpreter&) = delete;

    // Runs a script file; "-" reads standard input (shown as <stdin>). Imports are
    // relative to the file's folder. A file that cannot be read is an error of the
    // result, or, given `unreadable`, an empty result and the reason there.
    RunResult run_file(const std::string& path, ErrorMode mode = ErrorMode::StopAtFirst,
                       std::string* unreadable = nullptr);
    // Runs script text shown under `name`; imports are relative to `directory`.
    RunResult run_source(std::string name, std::string text,
                         ErrorMode mode = ErrorMode::StopAtFirst,
                         std::filesystem::path directory = ".");

    // A new, empty file scope (for `imp eval` without a file, and for sessions).
    ModuleId new_module(std::string name, std::filesystem::path directory = ".");
    // Lets a module bind a name again, replacing what it meant (REPL sessions, where
    // trying a variation of `r = 1` is the point). Files keep the once-only rule.
    void allow_rebinding(ModuleId module);
    // Runs more statements in an existing module's scope. With `undo_on_error`, a
    // failure removes every binding these statements made and keeps the previous
    // last value, leaving the module as it was.
    RunResult run_in_module(ModuleId module, std::string name, std::string text, bool undo_on_error);
    // Imports the file at `path` into a module, as `import "path"` there would; a
    // failure leaves the module as it was.
    RunResult import_into(ModuleId module, const std::string& path);
    // Evaluates one expression (the text named `name` in errors) in a module's scope.
    EvalResult evaluate(ModuleId module, std::string name, std::string text);

    // Parses text without running it (for showing its AST); the errors render with
    // render() like any others.
    ParseResult parse(std::string name, std::string text);

    // A module's binding (imported ones included), or null.
    const Value* lookup(ModuleId module, std::string_view name) const;
    std::vector<std::string> binding_names(ModuleId module) const;
    std::size_t binding_count(ModuleId module) const;   // binding_names(module).size()
    const std::optional<Value>& last_value(ModuleId module) const;
    const std::string& module_name(ModuleId module) const;

    // Calls a function value; used by builtins that take functions (CallContext::call).
    Value call(const Value& function, std::vector<Value> args, Span call_span);

    const SourceMap& sources() const { return sources_; }
    // Every file an import asked for, read or not, in the order asked (for watching a
    // script's files).
    const std::vector<std::filesystem::path>& imported_paths() const { return imported_paths_; }
    // The parameters of the files run so far, as declared and set, in order.
    const std::vector<ScriptParameter>& parameters() const { return parameters_; }
    const std::shared_ptr<Graph>& graph() const { return graph_; }
    const BuiltinRegistry& builtins() const { return *builtins_; }
    // The tapes of the shapes its queries (value, grad, ...) ask about, each compiled once.
    TapeMemo& tapes() { return tapes_; }
    std::ostream& out() const { return *out_; }
    void set_output(std::ostream& out) { out_ = &out; }

    void render(std::ostream& out, const Diagnostic& d, DiagnosticStyle style = {}) const;
    void render(std::ostream& out, const std::vector<Diagnostic>& ds, DiagnosticStyle style = {}) const;

private:
    struct Module;
    struct CallArgs;
    class RunScope;

    // Runs the program `make_program` gives (none: it reported why) in a module; with
    // `undo_on_error`, a failure removes its bindings again.
    RunResult run_undoable(ModuleId module, bool undo_on_error,
                           const std::function<std::shared_ptr<const Program>()>& make_program);
    ModuleId load_module(std::string name, std::string text, std::filesystem::path directory,
                         std::string key, bool takes_settings);
    void execute(Module& module, const Program& program);
    void execute_statement(Module& module, const Stmt& stmt);
    void import(Module& module, const ImportStmt& stmt);
    void check_not_bound(const Module& module, const std::string& name, Span span);
    void warn_if_hiding_builtin(const Module& module, const std::string& name, Span span);
    // Keeps a parsed expression (from `file`) alive for the interpreter's lifetime.
    const Expr& keep_expression(ExpressionParseResult parsed, FileId file);
    ScriptParameter declare_parameter(Module& module, const ParamStmt& stmt);
    Value setting_value(const ParameterSetting& setting, const ScriptParameter& p);
    void report(ScriptError& error);
    void stream_diagnostics();   // to options_.on_diagnostic, if set

    Value eval(const Expr& expr, Environment& env);
    Value eval_node(const NumberLiteral& n, const Expr& e, Environment& env);
    Value eval_node(const StringLiteral& n, const Expr& e, Environment& env);
    Value eval_node(const BoolLiteral& n, const Expr& e, Environment& env);
    Value eval_node(const NameRef& n, const Expr& e, Environment& env);
    Value eval_node(const VectorLiteral& n, const Expr& e, Environment& env);
    Value eval_node(const QuadricLiteral& n, const Expr& e, Environment& env);
    Value eval_node(const UnaryExpr& n, const Expr& e, Environment& env);
    Value eval_node(const BinaryExpr& n, const Expr& e, Environment& env);
    Value eval_node(const CallExpr& n, const Expr& e, Environment& env);
    Value eval_node(const IndexExpr& n, const Expr& e, Environment& env);
    Value eval_node(const IfExpr& n, const Expr& e, Environment& env);
    Value eval_node(const Comprehension& n, const Expr& e, Environment& env);
    Value eval_node(const LetExpr& n, const Expr& e, Environment& env);
    // The clauses of a comprehension from the k-th on, adding its items to `items`.
    void run_clauses(const Comprehension& n, std::size_t k, Environment& env, ListBuilder& items);
    // Warns, once per run for each place, where a local binding (`let`, `for`) hides
    // a name visible from `outer`.
    void warn_if_shadowing(const std::string& name, Span span, const Environment& outer, std::string_view construct);

    Value call_value(const Value& callee, CallArgs& args, Span call_span);
    Value call_user(const Function& fn, CallArgs& args, Span call_span);
    Value call_builtin(const Builtin& builtin, CallArgs& args, Span call_span);
    [[noreturn]] void unknown_name(const std::string& name, Span span, const Environment& env);
    [[noreturn]] void out_of_steps(Span span);

    InterpreterOptions options_;
    const BuiltinRegistry* builtins_;
    std::ostream* out_;
    SourceMap sources_;
    std::shared_ptr<Graph> graph_;
    std::shared_ptr<Environment> prelude_;
    std::vector<std::unique_ptr<Module>> modules_;
    std::vector<std::shared_ptr<const Program>> programs_;   // function bodies point into these
    std::vector<ModuleId> loading_;                          // import chain being loaded
    // Made on the first unknown name of a program, for the ones after it.
    std::unordered_map<const Program*, std::unique_ptr<Definitions>> definitions_;
    std::vector<std::filesystem::path> imported_paths_;
    TapeMemo tapes_;

    // State of the current run (set up by RunScope).
    std::vector<Diagnostic>* errors_ = nullptr;
    std::vector<Diagnostic>* warnings_ = nullptr;   // null: this run drops them
    ErrorMode mode_ = ErrorMode::StopAtFirst;
    StackLimit stack_limit_;
    std::optional<MemoryBudget> memory_budget_;
    std::size_t call_depth_ = 0;
    std::uint64_t steps_ = 0;
    bool out_of_steps_ = false;   // the run stops: every later statement would fail too
    std::size_t comprehension_depth_ = 0;   // comprehensions being evaluated now
    std::set<std::pair<FileId, std::uint32_t>> warned_shadows_;   // binders warned about this run
    int run_depth_ = 0;
    std::vector<ScriptParameter> parameters_;
    ModuleId settings_module_ = kNoModule;   // where -D settings are evaluated
    std::size_t streamed_errors_ = 0, streamed_warnings_ = 0;   // passed to on_diagnostic so far
};

}  // namespace imp
