#include "eval/interpreter.hpp"

#include <cmath>
#include <iostream>
#include <new>
#include <stdexcept>

#include <fmt/format.h>

#include "eval/builtins.hpp"
#include "eval/name_hints.hpp"
#include "eval/operators.hpp"
#include "parse/parser.hpp"
#include "source/read_file.hpp"
#include "source/suggest.hpp"
#include "source/utf8.hpp"

namespace imp {

// ---- Internal structures

struct Interpreter::Module {
    ModuleId id = kNoModule;
    std::string name;                  // as shown in messages
    std::string key;                   // canonical path; empty when not a file
    std::filesystem::path directory;   // imports are relative to this
    std::shared_ptr<Environment> scope;
    std::optional<Value> last_value;
    bool failed = false;
    bool failed_import = false;        // unknown names may stem from it: don't report them
    bool rebindable = false;           // a REPL session: binding a name again replaces it
    bool takes_settings = false;       // the file run: its parameters take -D settings
    // While its statements run: the program and the statement now running, so that a
    // name used before its definition can be told apart from one never defined.
    const Program* running_program = nullptr;
    const Stmt* running_statement = nullptr;
};

struct Interpreter::CallArgs {
    std::vector<Value> values;
    std::vector<Span> spans;
    struct Named {
        std::string name;
        Span name_span;
        Value value;
        Span value_span;
    };
    std::vector<Named> named;
};

// Sets up the per-run state (error list, mode, stack limit) for the outermost entry
// point; nested entries (imports, callbacks) keep the outer one.
class Interpreter::RunScope {
public:
    RunScope(Interpreter& in, std::vector<Diagnostic>& errors, std::vector<Diagnostic>* warnings, ErrorMode mode)
        : in_(in), saved_errors_(in.errors_), saved_warnings_(in.warnings_), saved_mode_(in.mode_) {
        if (in_.run_depth_++ == 0) {
            in_.stack_limit_ = StackLimit::for_current_thread();
            in_.memory_budget_.emplace(in_.options_.max_memory);
            in_.call_depth_ = 0;
            in_.steps_ = 0;
            in_.out_of_steps_ = false;
            in_.comprehension_depth_ = 0;
            in_.warned_shadows_.clear();
            in_.streamed_errors_ = in_.streamed_warnings_ = 0;
        }
        in_.errors_ = &errors;
        in_.warnings_ = warnings;
        in_.mode_ = mode;
    }
    ~RunScope() {
        // A file that failed was reported in this run. Forget it, so that importing
        // it again in a later run (a REPL input, after fixing it) reads it afresh.
        if (--in_.run_depth_ == 0) {
            for (auto& m : in_.modules_)
                if (m->failed) m->key.clear();
            in_.memory_budget_.reset();
        }
        in_.errors_ = saved_errors_;
        in_.warnings_ = saved_warnings_;
        in_.mode_ = saved_mode_;
    }
    RunScope(const RunScope&) = delete;
    RunScope& operator=(const RunScope&) = delete;

private:
    Interpreter& in_;
    std::vector<Diagnostic>* saved_errors_;
    std::vector<Diagnostic>* saved_warnings_;
    ErrorMode saved_mode_;
};

namespace {

// Calls listed under a runtime error, besides the outermost one.
constexpr std::size_t kListedInnerCalls = 3;

Diagnostic internal_failure(Span span, const std::exception& e) {
    if (dynamic_cast<const std::bad_alloc*>(&e))
        return Diagnostic::error(span, "out of memory while evaluating this");
    if (dynamic_cast<const std::length_error*>(&e)) return Diagnostic::error(span, e.what());   // a limit, such as a tape's
    return Diagnostic::error(span, "internal error while evaluating this (please report it)");
}

}  // namespace

// ---- Construction

EvalLimits& default_eval_limits() {
    static EvalLimits limits;
    return limits;
}

Interpreter::Interpreter(InterpreterOptions options)
    : options_(options),
      builtins_(options.builtins ? options.builtins : &default_builtins()),
      out_(options.out ? options.out : &std::cout),
      graph_(std::make_shared<Graph>()),
      prelude_(std::make_shared<Environment>()) {
    for (const Builtin* b : builtins_->list()) {
        Value value;
        if (b->is_constant) {
            CallContext ctx(*this, *b, Span{});
            Arguments none(*b, Span{}, {}, {}, {});
            value = b->fn(none, ctx);
        } else {
            auto f = std::make_shared<Function>();
            f->name = b->name;
            f->builtin = b;
            value = Value::function(std::move(f));
        }
        prelude_->define({b->name, std::move(value), Span{}, kNoModule, false});
    }
}

Interpreter::~Interpreter() {
    // Closures hold their defining scope, and scopes hold closures: break the cycles.
    for (auto& m : modules_) m->scope->clear();
}

// ---- Entry points

RunResult Interpreter::run_file(const std::string& path, ErrorMode mode, std::string* unreadable) {
    FileContents contents = read_source_file(path);
    if (!contents.text) {
        RunResult result;
        std::string why = fmt::format("cannot read `{}`: {}", path, contents.error);
        if (unreadable) *unreadable = std::move(why);
        else result.errors.push_back(Diagnostic::error(Span{}, std::move(why)));
        return result;
    }
    return run_source(script_name(path), std::move(*contents.text), mode, script_folder(path));
}

std::string script_name(const std::string& path) { return path == "-" ? "<stdin>" : path; }

std::filesystem::path script_folder(const std::string& path) {
    return path == "-" ? std::filesystem::path(".") : std::filesystem::path(path).parent_path();
}

RunResult Interpreter::run_source(std::string name, std::string text, ErrorMode mode,
                                  std::filesystem::path directory) {
    RunResult result;
    RunScope scope(*this, result.errors, &result.warnings, mode);
    std::string key;
    if (name != "<stdin>") {
        std::error_code ec;
        key = std::filesystem::weakly_canonical(std::filesystem::absolute(name, ec), ec).string();
    }
    result.module = load_module(std::move(name), std::move(text), std::move(directory), std::move(key), true);
    result.value = modules_[result.module]->last_value;
    return result;
}

ModuleId Interpreter::new_module(std::string name, std::filesystem::path directory) {
    auto m = std::make_unique<Module>();
    m->name = std::move(name);
    m->directory = std::move(directory);
    m->scope = std::make_shared<Environment>(prelude_);
    m->id = static_cast<ModuleId>(modules_.size());
    modules_.push_back(std::move(m));
    return static_cast<ModuleId>(modules_.size() - 1);
}

void Interpreter::allow_rebinding(ModuleId module) { modules_[module]->rebindable = true; }

RunResult Interpreter::run_in_module(ModuleId id, std::string name, std::string text, bool undo_on_error) {
    return run_undoable(id, undo_on_error, [&]() -> std::shared_ptr<const Program> {
        FileId file = sources_.add(std::move(name), std::move(text));
        if (auto problem = find_text_problem(sources_.file(file).text())) {
            auto at = static_cast<std::uint32_t>(problem->offset);
            errors_->push_back(Diagnostic::error({file, at, at + 1}, problem->message));
            return nullptr;
        }
        ParseResult parsed = parse_program(sources_.file(file), file);
        if (!parsed.ok()) {
            for (Diagnostic& d : parsed.errors) errors_->push_back(std::move(d));
            return nullptr;
        }
        return std::move(parsed.program);
    });
}

RunResult Interpreter::import_into(ModuleId id, const std::string& path) {
    return run_undoable(id, true, [&] {
        auto program = std::make_shared<Program>();
        Stmt stmt;
        stmt.node = ImportStmt{path, Span{}};
        program->statements.push_back(std::move(stmt));
        return program;
    });
}

RunResult Interpreter::run_undoable(ModuleId id, bool undo_on_error,
                                    const std::function<std::shared_ptr<const Program>()>& make_program) {
    RunResult result;
    result.module = id;
    RunScope scope(*this, result.errors, &result.warnings, undo_on_error ? ErrorMode::StopAtFirst : mode_);
    Module& module = *modules_[id];
    std::size_t bindings_before = module.scope->size();
    std::optional<Value> value_before = module.last_value;
    bool failed_before = module.failed, failed_import_before = module.failed_import;
    module.last_value.reset();

    if (std::shared_ptr<const Program> program = make_program()) {
        programs_.push_back(program);
        execute(module, *program);
    }
    if (!result.errors.empty() && undo_on_error) {
        module.scope->truncate(bindings_before);
        module.last_value = value_before;
        module.failed = failed_before;
        module.failed_import = failed_import_before;
    } else if (!module.last_value) {
        module.last_value = value_before;
    } else {
        result.value = module.last_value;
    }
    return result;
}

EvalResult Interpreter::evaluate(ModuleId id, std::string name, std::string text) {
    EvalResult result;
    RunScope scope(*this, result.errors, nullptr, ErrorMode::StopAtFirst);
    FileId file = sources_.add(std::move(name), std::move(text));
    if (auto problem = find_text_problem(sources_.file(file).text())) {
        auto at = static_cast<std::uint32_t>(problem->offset);
        result.errors.push_back(Diagnostic::error({file, at, at + 1}, problem->message));
        return result;
    }
    ExpressionParseResult parsed = parse_expression(sources_.file(file), file);
    if (!parsed.ok()) {
        result.errors = std::move(parsed.errors);
        result.incomplete = parsed.incomplete;
        return result;
    }
    const Expr& expr = keep_expression(std::move(parsed), file);
    try {
        result.value = eval(expr, *modules_[id]->scope);
    } catch (ScriptError& e) {
        report(e);
    } catch (const std::exception& e) {
        result.errors.push_back(internal_failure(expr.span, e));
    }
    if (!result.errors.empty()) result.value.reset();
    return result;
}

const Expr& Interpreter::keep_expression(ExpressionParseResult parsed, FileId file) {
    // Values made from the expression may refer to it later: it lives as a program.
    auto program = std::make_shared<Program>();
    program->file = file;
    program->memory = std::move(parsed.memory);
    Stmt stmt;
    stmt.span = parsed.expr->span;
    stmt.node = ExprStmt{std::move(parsed.expr)};
    program->statements.push_back(std::move(stmt));
    programs_.push_back(program);
    return *std::get<ExprStmt>(program->statements.back().node).expr;
}

ParseResult Interpreter::parse(std::string name, std::string text) {
    MemoryBudget budget(options_.max_memory);
    FileId file = sources_.add(std::move(name), std::move(text));
    if (auto problem = find_text_problem(sources_.file(file).text())) {
        ParseResult result;
        result.program = std::make_unique<Program>();
        auto at = static_cast<std::uint32_t>(problem->offset);
        result.errors.push_back(Diagnostic::error({file, at, at + 1}, problem->message));
        return result;
    }
    return parse_program(sources_.file(file), file);
}

const Value* Interpreter::lookup(ModuleId id, std::string_view name) const {
    const Binding* b = modules_[id]->scope->find_local(name);
    return b && !b->poisoned ? &b->value : nullptr;
}

std::vector<std::string> Interpreter::binding_names(ModuleId id) const {
    std::vector<std::string> out;
    const Environment& scope = *modules_[id]->scope;
    for (const Binding& b : scope.bindings())
        if (scope.find_local(b.name) == &b) out.push_back(b.name);   // newest binding only
    return out;
}

std::size_t Interpreter::binding_count(ModuleId id) const { return modules_[id]->scope->name_count(); }

const std::optional<Value>& Interpreter::last_value(ModuleId id) const { return modules_[id]->last_value; }

const std::string& Interpreter::module_name(ModuleId id) const { return modules_[id]->name; }

void Interpreter::render(std::ostream& out, const Diagnostic& d, DiagnosticStyle style) const {
    render_diagnostic(out, sources_, d, style);
}

void Interpreter::render(std::ostream& out, const std::vector<Diagnostic>& ds, DiagnosticStyle style) const {
    for (const Diagnostic& d : ds) render(out, d, style);
}

// ---- Modules and statements

ModuleId Interpreter::load_module(std::string name, std::string text, std::filesystem::path directory,
                                  std::string key, bool takes_settings) {
    ModuleId id = new_module(std::move(name), std::move(directory));
    modules_[id]->key = std::move(key);
    modules_[id]->takes_settings = takes_settings;
    Module& module = *modules_[id];

    FileId file = sources_.add(module.name, std::move(text));
    const SourceFile& source = sources_.file(file);
    if (auto problem = find_text_problem(source.text())) {
        auto at = static_cast<std::uint32_t>(problem->offset);
        errors_->push_back(Diagnostic::error({file, at, at + 1}, problem->message));
        module.failed = true;
        stream_diagnostics();
        return id;
    }
    ParseResult parsed = parse_program(source, file);
    if (!parsed.ok()) {
        // A script with syntax errors is not run: its meaning is unclear.
        for (Diagnostic& d : parsed.errors) errors_->push_back(std::move(d));
        module.failed = true;
        stream_diagnostics();
        return id;
    }
    std::shared_ptr<const Program> program = std::move(parsed.program);
    programs_.push_back(program);
    loading_.push_back(id);
    execute(module, *program);
    loading_.pop_back();
    return id;
}

void Interpreter::execute(Module& module, const Program& program) {
    struct Running {
        Module& module;
        const Program* program;
        const Stmt* statement;
        Running(Module& m, const Program& p)
            : module(m), program(m.running_program), statement(m.running_statement) {
            module.running_program = &p;
        }
        ~Running() {
            module.running_program = program;
            module.running_statement = statement;
        }
        Running(const Running&) = delete;
        Running& operator=(const Running&) = delete;
    } running(module, program);
    for (const Stmt& stmt : program.statements) {
        module.running_statement = &stmt;
        bool stop = false;
        try {
            execute_statement(module, stmt);
        } catch (ScriptError& e) {
            report(e);
            module.failed = true;
            // Later uses of a binding that failed stop quietly instead of
            // reporting "unknown name" for a mistake already shown.
            if (auto binder = binder_of(stmt); binder && !std::holds_alternative<FnStmt>(stmt.node) &&
                                               !module.scope->find_local(binder->name))
                module.scope->define({std::string(binder->name), Value(), binder->name_span, kNoModule, true});
            stop = mode_ == ErrorMode::StopAtFirst || out_of_steps_;
        } catch (const std::exception& e) {
            errors_->push_back(internal_failure(stmt.span, e));
            module.failed = true;
            stop = mode_ == ErrorMode::StopAtFirst;
        }
        stream_diagnostics();
        if (stop) return;
    }
}

void Interpreter::stream_diagnostics() {
    if (!options_.on_diagnostic || run_depth_ != 1) return;
    if (warnings_)
        for (; streamed_warnings_ < warnings_->size(); ++streamed_warnings_)
            options_.on_diagnostic((*warnings_)[streamed_warnings_]);
    for (; streamed_errors_ < errors_->size(); ++streamed_errors_) options_.on_diagnostic((*errors_)[streamed_errors_]);
}

void Interpreter::report(ScriptError& e) {
    if (e.already_reported) {
        // Never fail without a word, even if the first report went elsewhere.
        if (errors_->empty())
            errors_->push_back(Diagnostic::error(e.diagnostic.span, "this failed because of an earlier error"));
        return;
    }
    for (Diagnostic& call : e.inner_calls) e.diagnostic.notes.push_back(std::move(call));
    if (e.omitted_calls > 0)
        e.diagnostic.notes.push_back(Diagnostic::note(
            Span{}, fmt::format("... and {} more {}", e.omitted_calls, e.omitted_calls == 1 ? "call" : "calls"),
            false));
    if (e.outermost_call) e.diagnostic.notes.push_back(std::move(*e.outermost_call));
    errors_->push_back(std::move(e.diagnostic));
}

void Interpreter::check_not_bound(const Module& module, const std::string& name, Span span) {
    if (module.rebindable) return;
    const Binding* previous = module.scope->find_local(name);
    if (!previous) return;
    ScriptError e(span, fmt::format("`{}` is already defined; a name can be bound only once in a file", name));
    if (previous->span.has_file()) e.diagnostic.notes.push_back(Diagnostic::note(previous->span, "first defined here"));
    throw e;
}

void Interpreter::warn_if_hiding_builtin(const Module& module, const std::string& name, Span span) {
    if (!warnings_ || module.scope->find(name) != prelude_->find_local(name)) return;
    if (const Builtin* builtin = builtins_->find(name)) warnings_->push_back(hidden_builtin_warning(*builtin, span));
}

void Interpreter::execute_statement(Module& module, const Stmt& stmt) {
    Module* m = &module;
    std::visit(
        [&](const auto& node) {
            using T = std::decay_t<decltype(node)>;
            ModuleId self = m->id;
            if constexpr (std::is_same_v<T, LetStmt>) {
                check_not_bound(*m, node.name, node.name_span);
                Value v = eval(*node.value, *m->scope);
                warn_if_hiding_builtin(*m, node.name, node.name_span);
                m->scope->define({node.name, std::move(v), node.name_span, self, false});
            } else if constexpr (std::is_same_v<T, ParamStmt>) {
                check_not_bound(*m, node.name, node.name_span);
                ScriptParameter p = declare_parameter(*m, node);
                warn_if_hiding_builtin(*m, node.name, node.name_span);
                m->scope->define({node.name, p.value, node.name_span, self, false});
                if (m->takes_settings) parameters_.push_back(std::move(p));
            } else if constexpr (std::is_same_v<T, FnStmt>) {
                check_not_bound(*m, node.name, node.name_span);
                auto f = std::make_shared<Function>();
                f->name = node.name;
                f->decl = &node;
                f->scope = m->scope;
                warn_if_hiding_builtin(*m, node.name, node.name_span);
                m->scope->define({node.name, Value::function(std::move(f)), node.name_span, self, false});
            } else if constexpr (std::is_same_v<T, ImportStmt>) {
                import(*m, node);
            } else {
                m->last_value = eval(*node.expr, *m->scope);
            }
        },
        stmt.node);
}

ScriptParameter Interpreter::declare_parameter(Module& module, const ParamStmt& node) {
    ScriptParameter p;
    p.name = node.name;
    p.description = node.description;
    p.span = node.name_span;
    p.default_value = eval(*node.value, *module.scope);
    for (const NamedArg& option : node.options) {
        Value v = eval(*option.value, *module.scope);
        if (option.name == "choices") {
            if (!v.is_vector() || v.as_vector().empty())
                throw ScriptError(option.value->span, "choices must be a vector of one value or more");
            p.choices = v.as_vector();
        } else {
            if (!v.is_number() || !std::isfinite(v.as_number()))
                throw ScriptError(option.value->span, fmt::format("{} must be a finite number", option.name));
            (option.name == "min" ? p.min : p.max) = v.as_number();
        }
    }
    if (std::string problem = check_parameter_declaration(p); !problem.empty())
        throw ScriptError(node.value->span, problem);
    p.value = p.default_value;
    if (!module.takes_settings) return p;
    for (const ParameterSetting& setting : options_.parameter_settings)
        if (setting.name == p.name) {
            p.value = setting_value(setting, p);
            p.set = true;
        }
    return p;
}

// Reads a -D setting as an expression of its own (named `-D NAME` in messages), in a
// scope with the builtins and nothing of the script's.
Value Interpreter::setting_value(const ParameterSetting& setting, const ScriptParameter& p) {
    auto declared_here = [&](ScriptError e) {
        e.diagnostic.notes.push_back(Diagnostic::note(p.span, fmt::format("`{}` is declared here", p.name)));
        return e;
    };
    if (auto problem = find_text_problem(setting.text))
        throw declared_here(ScriptError(p.span, fmt::format("-D {}: {}", p.name, problem->message)));
    if (settings_module_ == kNoModule) settings_module_ = new_module("-D");
    FileId file = sources_.add("-D " + setting.name, setting.text);
    const Span whole{file, 0, static_cast<std::uint32_t>(setting.text.size())};
    ExpressionParseResult parsed = parse_expression(sources_.file(file), file);
    Value value;
    if (parsed.ok()) {
        const Expr& expr = keep_expression(std::move(parsed), file);
        try {
            value = eval(expr, *modules_[settings_module_]->scope);
        } catch (ScriptError& e) {
            if (!p.default_value.is_string()) throw declared_here(std::move(e));
            value = Value::string(setting.text);
        }
    } else if (p.default_value.is_string()) {
        value = Value::string(setting.text);
    } else {
        throw declared_here(ScriptError(parsed.errors.front()));
    }
    if (std::string problem = check_parameter_value(p, value); !problem.empty())
        throw declared_here(ScriptError(whole, problem));
    return value;
}

void Interpreter::import(Module& module, const ImportStmt& stmt) {
    // The folder tree imports may come from: that of the chain's first module. What a
    // REPL session imports is the user's own choice, and starts a chain of its own.
    const bool from_session = loading_.empty() && module.rebindable;
    ImportPolicy policy = options_.imports;
    policy.allow_any = policy.allow_any || from_session;
    const std::filesystem::path& tree = loading_.empty() ? module.directory : modules_[loading_.front()]->directory;
    ResolvedImport where = resolve_import(policy, module.directory, tree, stmt.path);
    std::filesystem::path path = where.path;
    std::string shown = path.string();
    if (shown == "-") shown = "./-";   // a file named "-", not standard input
    std::error_code ec;
    std::string key = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec).string();

    auto refuse = [&](const std::string& why) {
        module.failed_import = true;
        throw ScriptError(stmt.path_span, fmt::format("cannot import `{}`: {}", shown, why));
    };
    if (!where.error.empty()) refuse(where.error);

    auto fail_quietly = [&] {
        module.failed_import = true;
        ScriptError e(stmt.path_span, "");
        e.already_reported = true;
        throw e;
    };

    // Already loaded, or being loaded further up the import chain?
    const Module* imported = nullptr;
    for (const auto& other : modules_) {
        if (other->key.empty() || other->key != key) continue;
        for (std::size_t i = 0; i < loading_.size(); ++i) {
            if (modules_[loading_[i]].get() != other.get()) continue;
            std::string chain;
            for (std::size_t j = i; j < loading_.size(); ++j) chain += modules_[loading_[j]]->name + " -> ";
            module.failed_import = true;
            throw ScriptError(stmt.path_span, fmt::format("import cycle: {}{}", chain, other->name));
        }
        imported = other.get();
        break;
    }
    if (!imported) {
        imported_paths_.push_back(path);
        if (loading_.size() >= kMaxImportDepth)
            refuse(fmt::format("imports are nested more than {} deep", kMaxImportDepth));
        FileContents contents = read_regular_file(shown, kMaxImportBytes);
        if (!contents.text) refuse(contents.error);
        // Shown nowhere: a file that is not text may hold anything.
        if (auto problem = find_text_problem(*contents.text))
            refuse("it is not imp source (" + problem->message.substr(0, problem->message.find(';')) + ")");
        // The first module's folder stays the chain's tree while the imports load.
        struct ChainStart {
            std::vector<ModuleId>& loading;
            bool pushed;
            ~ChainStart() {
                if (pushed) loading.pop_back();
            }
        } chain_start{loading_, loading_.empty() && !from_session};
        if (chain_start.pushed) loading_.push_back(module.id);
        ModuleId id = load_module(shown, std::move(*contents.text), path.parent_path(), key, false);
        imported = modules_[id].get();
    }
    if (imported->failed) fail_quietly();

    for (const Binding& b : imported->scope->bindings()) {
        if (const Binding* existing = module.scope->find_local(b.name)) {
            bool same = existing->origin == b.origin && existing->span.file == b.span.file &&
                        existing->span.begin == b.span.begin;
            if (same) continue;   // the same definition, reached through two imports
            if (module.rebindable) {
                module.scope->define(b);   // a session takes the imported definition
                continue;
            }
            ScriptError e(stmt.path_span, fmt::format("importing `{}` would bind `{}` a second time", shown, b.name));
            if (existing->span.has_file())
                e.diagnostic.notes.push_back(Diagnostic::note(existing->span, fmt::format("`{}` is already defined here", b.name)));
            if (b.span.has_file())
                e.diagnostic.notes.push_back(Diagnostic::note(b.span, fmt::format("`{}` defines it here", shown)));
            throw e;
        }
        module.scope->define(b);
    }
}

// ---- Expressions

Value Interpreter::eval(const Expr& expr, Environment& env) {
    if (stack_limit_.exceeded())
        throw ScriptError(expr.span, "evaluation needs more stack than is available here "
                                     "(the nesting of calls and expressions is too deep)");
    if (++steps_ > options_.max_steps) out_of_steps(expr.span);
    try {
        return std::visit([&](const auto& node) { return eval_node(node, expr, env); }, expr.node);
    } catch (const LimitExceeded& e) {
        // The innermost expression that was being evaluated made the value.
        throw ScriptError(expr.span, e.what());
    }
}

void Interpreter::out_of_steps(Span span) {
    out_of_steps_ = true;
    std::string_view why = comprehension_depth_ > 0 ? "a comprehension may have too many items, or the script may "
                                                      "loop for ever through recursion"
                                                    : "the script may loop for ever through recursion";
    throw ScriptError(span, fmt::format("evaluation stopped after {} steps: {} (raise the limit with --max-steps "
                                        "or IMP_MAX_STEPS)",
                                        options_.max_steps, why));
}

Value Interpreter::eval_node(const NumberLiteral& n, const Expr&, Environment&) { return Value::number(n.value); }

Value Interpreter::eval_node(const StringLiteral& n, const Expr&, Environment&) { return Value::string(n.value); }

Value Interpreter::eval_node(const BoolLiteral& n, const Expr&, Environment&) { return Value::boolean(n.value); }

Value Interpreter::eval_node(const NameRef& n, const Expr& e, Environment& env) {
    const Binding* b = env.find(n.name);
    if (!b) unknown_name(n.name, e.span, env);
    if (b->poisoned) {
        ScriptError quiet(e.span, "");
        quiet.already_reported = true;
        throw quiet;
    }
    return b->value;
}

void Interpreter::unknown_name(const std::string& name, Span span, const Environment& env) {
    // After a failed import the name may well be one it would have provided. The
    // innermost file scope is the file whose later definitions the message can name.
    const Module* file = nullptr;
    for (const Environment* scope = &env; scope; scope = scope->parent().get())
        for (const auto& m : modules_) {
            if (m->scope.get() != scope) continue;
            if (m->failed_import) {
                ScriptError quiet(span, "");
                quiet.already_reported = true;
                throw quiet;
            }
            if (!file) file = m.get();
        }
    const Stmt* pending = nullptr;
    if (file && file->running_program) {
        auto& definitions = definitions_[file->running_program];
        if (!definitions) definitions = std::make_unique<Definitions>(*file->running_program);
        pending = definitions->find(name);
    }
    bool running = pending && pending == file->running_statement;
    throw ScriptError(span, unknown_name_message(name, env, pending, running, sources_));
}

Value Interpreter::eval_node(const VectorLiteral& n, const Expr&, Environment& env) {
    std::vector<Value> items;
    items.reserve(n.items.size());
    for (const ExprPtr& item : n.items) items.push_back(eval(*item, env));
    return Value::vector(std::move(items));
}

Value Interpreter::eval_node(const QuadricLiteral& n, const Expr& e, Environment& env) {
    const Builtin* quadric = builtins_->find("quadric");
    if (!quadric) throw ScriptError(e.span, "quadric is not available in this build of imp");
    CallArgs args;
    std::vector<Value> items;
    for (const ExprPtr& item : n.items) items.push_back(eval(*item, env));
    args.values.push_back(Value::vector(std::move(items)));
    args.spans.push_back(e.span);
    return call_builtin(*quadric, args, e.span);
}

Value Interpreter::eval_node(const UnaryExpr& n, const Expr&, Environment& env) {
    return apply_unary(n.op, eval(*n.operand, env), n.op_span);
}

Value Interpreter::eval_node(const BinaryExpr& n, const Expr&, Environment& env) {
    if (n.op == BinaryOp::And || n.op == BinaryOp::Or) {
        Value left = eval(*n.left, env);
        if (!left.is_bool())
            throw ScriptError(n.op_span, fmt::format("`{}` needs two bools, got {} on the left{}",
                                                     binary_op_symbol(n.op), left.type_name(),
                                                     left.is_shape() ? shape_operator_hint(n.op) : ""));
        if (left.as_bool() == (n.op == BinaryOp::Or)) return left;
        Value right = eval(*n.right, env);
        if (!right.is_bool())
            throw ScriptError(n.op_span, fmt::format("`{}` needs two bools, got {} on the right",
                                                     binary_op_symbol(n.op), right.type_name()));
        return right;
    }
    Value left = eval(*n.left, env);
    Value right = eval(*n.right, env);
    return apply_binary(n.op, left, right, n.op_span);
}

Value Interpreter::eval_node(const CallExpr& n, const Expr& e, Environment& env) {
    Value callee = eval(*n.callee, env);
    CallArgs args;
    args.values.reserve(n.args.size());
    for (const ExprPtr& a : n.args) {
        args.values.push_back(eval(*a, env));
        args.spans.push_back(a->span);
    }
    for (const NamedArg& a : n.named) args.named.push_back({a.name, a.name_span, eval(*a.value, env), a.value->span});
    if (!callee.is_function()) {
        std::string what = std::holds_alternative<NameRef>(n.callee->node)
                               ? fmt::format("`{}` is {}", std::get<NameRef>(n.callee->node).name,
                                             with_article(callee.type_name()))
                               : fmt::format("this is {}", with_article(callee.type_name()));
        throw ScriptError(n.callee->span, fmt::format("{}, not a function; only functions can be called", what));
    }
    return call_value(callee, args, e.span);
}

Value Interpreter::eval_node(const IndexExpr& n, const Expr&, Environment& env) {
    Value target = eval(*n.target, env);
    Value index = eval(*n.index, env);
    if (!target.is_vector())
        throw ScriptError(n.target->span, fmt::format("only vectors can be indexed, this is {}",
                                                      with_article(target.type_name())));
    if (!index.is_number())
        throw ScriptError(n.index->span, fmt::format("an index must be a number, got {}", index.type_name()));
    double i = index.as_number();
    const auto& items = target.as_vector();
    if (std::floor(i) != i)
        throw ScriptError(n.index->span, fmt::format("an index must be a whole number, got {}", format_number(i)));
    // Negative indices count from the end: -1 is the last item.
    const auto length = static_cast<double>(items.size());
    if (i < -length || i >= length)
        throw ScriptError(n.index->span,
                          fmt::format("index {} is out of range for a vector of length {}{}", format_number(i),
                                      items.size(),
                                      i < 0 && !items.empty()
                                          ? fmt::format(" (-1 is the last item, -{} the first)", items.size())
                                          : ""));
    return items[static_cast<std::size_t>(i < 0 ? i + length : i)];
}

Value Interpreter::eval_node(const IfExpr& n, const Expr&, Environment& env) {
    Value condition = eval(*n.condition, env);
    if (!condition.is_bool())
        throw ScriptError(n.condition->span, fmt::format("the condition of `if` must be a bool, got {}",
                                                         condition.type_name()));
    return eval(condition.as_bool() ? *n.then_branch : *n.else_branch, env);
}

namespace {

// The scope of a `let` or of a comprehension's `for`, inside `outer`. It lives only
// while its body is evaluated, and no value keeps a scope other than a file's (user
// functions close over their file), so it need not own its parent.
Environment local_scope(Environment& outer) {
    return Environment(std::shared_ptr<Environment>(std::shared_ptr<Environment>(), &outer));
}

}  // namespace

Value Interpreter::eval_node(const Comprehension& n, const Expr&, Environment& env) {
    struct Inside {
        std::size_t& depth;
        explicit Inside(std::size_t& d) : depth(d) { ++depth; }
        ~Inside() { --depth; }
        Inside(const Inside&) = delete;
        Inside& operator=(const Inside&) = delete;
    } inside(comprehension_depth_);
    ListBuilder items;
    run_clauses(n, 0, env, items);
    return items.finish();
}

void Interpreter::run_clauses(const Comprehension& n, std::size_t k, Environment& env, ListBuilder& items) {
    if (k == n.clauses.size()) return items.push(eval(*n.item, env));
    const ComprehensionClause& clause = n.clauses[k];
    const Value value = eval(*clause.expr, env);
    if (!clause.is_for()) {
        if (!value.is_bool())
            throw ScriptError(clause.expr->span, fmt::format("the condition of `if` in a comprehension must be a "
                                                             "bool, got {}",
                                                             value.type_name()));
        if (value.as_bool()) run_clauses(n, k + 1, env, items);
        return;
    }
    if (!value.is_vector())
        throw ScriptError(clause.expr->span,
                          fmt::format("`for` goes over the items of a vector, got {}{}", with_article(value.type_name()),
                                      value.is_number() ? "; for the numbers 0 to n - 1 write range(n)" : ""));
    warn_if_shadowing(clause.name, clause.name_span, env, "for");
    Environment scope = local_scope(env);
    for (const Value& item : value.as_vector()) {
        scope.truncate(0);
        scope.define({clause.name, item, clause.name_span, kNoModule, false});
        run_clauses(n, k + 1, scope, items);
    }
}

Value Interpreter::eval_node(const LetExpr& n, const Expr&, Environment& env) {
    Environment scope = local_scope(env);
    for (const LocalBinding& binding : n.bindings) {
        Value value = eval(*binding.value, scope);
        warn_if_shadowing(binding.name, binding.name_span, scope, "let");
        scope.define({binding.name, std::move(value), binding.name_span, kNoModule, false});
    }
    return eval(*n.body, scope);
}

void Interpreter::warn_if_shadowing(const std::string& name, Span span, const Environment& outer,
                                    std::string_view construct) {
    if (!warnings_) return;
    const Binding* hidden = outer.find(name);
    if (!hidden || !warned_shadows_.insert({span.file, span.begin}).second) return;
    const Builtin* builtin = hidden == prelude_->find_local(name) ? builtins_->find(name) : nullptr;
    warnings_->push_back(shadowing_warning(name, span, *hidden, builtin, construct));
}

// ---- Calls

Value Interpreter::call(const Value& function, std::vector<Value> args, Span call_span) {
    CallArgs call_args;
    call_args.spans.assign(args.size(), call_span);
    call_args.values = std::move(args);
    if (!function.is_function())
        throw ScriptError(call_span, fmt::format("expected a function, got {}", function.type_name()));
    return call_value(function, call_args, call_span);
}

Value Interpreter::call_value(const Value& callee, CallArgs& args, Span call_span) {
    const Function& f = callee.as_function();
    if (f.is_builtin()) return call_builtin(*f.builtin, args, call_span);
    return call_user(f, args, call_span);
}

namespace {

std::string count_text(std::size_t n) { return fmt::format("{} argument{}", n, n == 1 ? "" : "s"); }

}  // namespace

Value Interpreter::call_user(const Function& fn, CallArgs& args, Span call_span) {
    const FnStmt& decl = *fn.decl;
    if (args.values.size() > decl.params.size()) {
        std::size_t required = 0;
        for (const Param& p : decl.params) required += p.default_value ? 0 : 1;
        throw ScriptError(args.spans[decl.params.size()],
                          fmt::format("`{}` takes {}{}, got {}", fn.name,
                                      required == decl.params.size() ? "" : "at most ",
                                      count_text(decl.params.size()), args.values.size()));
    }
    std::vector<std::optional<Value>> slots(decl.params.size());
    for (std::size_t i = 0; i < args.values.size(); ++i) slots[i] = std::move(args.values[i]);
    std::unordered_map<std::string_view, std::size_t> positions;   // of the parameters, by name
    if (!args.named.empty())
        for (std::size_t i = 0; i < decl.params.size(); ++i) positions.emplace(decl.params[i].name, i);
    for (CallArgs::Named& named : args.named) {
        auto found = positions.find(named.name);
        std::size_t index = found == positions.end() ? decl.params.size() : found->second;
        if (index == decl.params.size()) {
            std::vector<std::string> names;
            for (const Param& p : decl.params) names.push_back(p.name);
            std::string message = fmt::format("`{}` has no parameter `{}`", fn.name, named.name);
            if (auto near = nearest_name(named.name, names)) message += fmt::format("; did you mean `{}`?", *near);
            throw ScriptError(named.name_span, message);
        }
        if (slots[index])
            throw ScriptError(named.name_span, fmt::format("argument `{}` is given twice (by position and by name)",
                                                           named.name));
        slots[index] = std::move(named.value);
    }

    if (call_depth_ >= options_.max_call_depth)
        throw ScriptError(call_span, fmt::format("too much recursion: more than {} nested calls",
                                                 options_.max_call_depth));
    struct DepthCount {
        std::size_t& depth;
        explicit DepthCount(std::size_t& d) : depth(d) { ++depth; }
        ~DepthCount() { --depth; }
    } depth_count(call_depth_);

    try {
        auto frame = std::make_shared<Environment>(fn.scope);
        for (std::size_t i = 0; i < decl.params.size(); ++i) {
            const Param& p = decl.params[i];
            if (!slots[i]) {
                if (!p.default_value) {
                    ScriptError e(call_span, fmt::format("`{}` needs an argument for `{}`", fn.name, p.name));
                    e.diagnostic.notes.push_back(Diagnostic::note(decl.name_span, fmt::format("`{}` is defined here", fn.name)));
                    throw e;
                }
                // Defaults are evaluated at the call and may use earlier parameters.
                slots[i] = eval(*p.default_value, *frame);
            }
            frame->define({p.name, std::move(*slots[i]), p.span, kNoModule, false});
        }
        return eval(*decl.body, *frame);
    } catch (ScriptError& e) {
        if (!e.already_reported) {
            Diagnostic here = Diagnostic::note(call_span, fmt::format("in `{}`, called here", fn.name), false);
            if (e.inner_calls.size() < kListedInnerCalls) {
                e.inner_calls.push_back(std::move(here));
            } else {
                if (e.outermost_call) ++e.omitted_calls;
                e.outermost_call = std::move(here);
            }
        }
        throw;
    }
}

Value Interpreter::call_builtin(const Builtin& builtin, CallArgs& args, Span call_span) {
    if (builtin.is_constant)
        throw ScriptError(call_span, fmt::format("`{}` is a constant, not a function", builtin.name));
    std::size_t fixed = builtin.params.size() - (builtin.is_variadic() ? 1 : 0);
    auto signature_note = [&](ScriptError& e) {
        e.diagnostic.notes.push_back(Diagnostic::note(Span{}, fmt::format("the signature is {}", builtin.signature), false));
    };

    std::vector<Arguments::Slot> slots(fixed);
    for (auto& s : slots) s.span = call_span;
    std::vector<Value> rest;
    std::vector<Span> rest_spans;
    for (std::size_t i = 0; i < args.values.size(); ++i) {
        if (i < fixed) {
            slots[i] = {std::move(args.values[i]), args.spans[i]};
        } else if (builtin.is_variadic()) {
            rest.push_back(std::move(args.values[i]));
            rest_spans.push_back(args.spans[i]);
        } else {
            ScriptError e(args.spans[i], fmt::format("`{}` takes {}{}, got {}", builtin.name,
                                                     builtin.required_count() == fixed ? "" : "at most ",
                                                     count_text(fixed), args.values.size()));
            signature_note(e);
            throw e;
        }
    }
    for (CallArgs::Named& named : args.named) {
        std::size_t index = fixed;
        for (std::size_t i = 0; i < fixed; ++i)
            if (builtin.params[i].name == named.name) index = i;
        if (index == fixed) {
            std::vector<std::string> names;
            for (std::size_t i = 0; i < fixed; ++i) names.push_back(builtin.params[i].name);
            std::string message = fmt::format("`{}` has no parameter `{}`", builtin.name, named.name);
            if (auto near = nearest_name(named.name, names)) message += fmt::format("; did you mean `{}`?", *near);
            ScriptError e(named.name_span, message);
            signature_note(e);
            throw e;
        }
        if (slots[index].value)
            throw ScriptError(named.name_span, fmt::format("argument `{}` is given twice (by position and by name)",
                                                           named.name));
        slots[index] = {std::move(named.value), named.value_span};
    }
    for (std::size_t i = 0; i < fixed; ++i) {
        if (!slots[i].value && !builtin.params[i].optional) {
            ScriptError e(call_span, fmt::format("`{}` needs an argument for `{}`", builtin.name, builtin.params[i].name));
            signature_note(e);
            throw e;
        }
    }
    Arguments arguments(builtin, call_span, std::move(slots), std::move(rest), std::move(rest_spans));
    CallContext ctx(*this, builtin, call_span);
    return builtin.fn(arguments, ctx);
}

// ---- CallContext (declared in builtin_registry.hpp)

Graph& CallContext::graph() const { return *interpreter_.graph(); }

const std::shared_ptr<Graph>& CallContext::graph_ptr() const { return interpreter_.graph(); }

TapeMemo& CallContext::tapes() const { return interpreter_.tapes(); }

std::ostream& CallContext::out() const { return interpreter_.out(); }

void CallContext::error(std::string message) const { throw ScriptError(span_, std::move(message)); }

Value CallContext::call(const Value& function, std::vector<Value> args) const {
    return interpreter_.call(function, std::move(args), span_);
}

}  // namespace imp
