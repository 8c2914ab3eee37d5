#include "repl/repl.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "base/text.hpp"
#include "app/meshable.hpp"
#include "repl/commands.hpp"
#include "repl/help.hpp"
#include "repl/interrupt.hpp"
#include "repl/point_report.hpp"
#include "repl/words.hpp"
#include "scan/scanner.hpp"
#include "source/read_file.hpp"
#include "source/suggest.hpp"
#include "source/utf8.hpp"

namespace imp {

namespace {

constexpr const char* kSessionName = "<repl>";

std::string canonical(const std::string& path) {
    std::error_code ec;
    return std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec).string();
}

std::string vector_text(glm::dvec3 v) {
    return "[" + format_number(v.x) + ", " + format_number(v.y) + ", " + format_number(v.z) + "]";
}

// One line about a binding for :list.
std::string describe_binding(const Value& v) {
    if (v.is_shape()) return shape_summary(v.as_shape());
    if (v.is_profile()) return profile_summary(v.as_profile());
    if (v.is_function() && !v.as_function().is_builtin() && v.as_function().decl) {
        const FnStmt& decl = *v.as_function().decl;
        std::string out = "fn " + decl.name + "(";
        for (std::size_t i = 0; i < decl.params.size(); ++i) {
            if (i) out += ", ";
            out += decl.params[i].name;
            if (decl.params[i].default_value) out += " = ...";
        }
        return out + ")";
    }
    std::string text = format_value(v);
    constexpr std::size_t kMaxShown = 60;
    if (text.size() > kMaxShown) text = text.substr(0, kMaxShown - 3) + "...";
    return text;
}

// "1 binding", "3 bindings".
std::string count_text(std::size_t n, std::string_view noun) {
    return std::to_string(n) + " " + std::string(noun) + (n == 1 ? "" : "s");
}

bool has_comment(std::string_view line) {
    bool in_string = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        char c = line[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '#') {
            return true;
        }
    }
    return false;
}

}  // namespace

struct Repl::State {
    std::unique_ptr<Interpreter> interpreter;
    std::unique_ptr<Session> session;
    std::size_t binding_count() const { return interpreter->binding_count(session->module()); }
};

Repl::Repl(ReplOptions options)
    : options_(std::move(options)),
      out_(options_.out ? *options_.out : std::cout),
      err_(options_.err ? *options_.err : std::cerr),
      state_(make_state()) {}

Repl::~Repl() = default;

std::unique_ptr<Repl::State> Repl::make_state() const {
    auto state = std::make_unique<State>();
    InterpreterOptions options;
    options.out = &out_;
    options.imports = options_.imports;
    state->interpreter = std::make_unique<Interpreter>(options);
    state->session = std::make_unique<Session>(*state->interpreter, kSessionName);
    return state;
}

Interpreter& Repl::interpreter() const { return *state_->interpreter; }
ModuleId Repl::module() const { return state_->session->module(); }

// ---- The loop

int Repl::run(LineReader& reader) {
    if (reader.interactive() && !options_.greeting.empty()) out_ << options_.greeting << '\n';
    std::vector<std::string> lines;   // of the input being typed
    for (;;) {
        out_.flush();
        ReadResult read = reader.read_line(lines.empty() ? kPrompt : kContinuationPrompt);
        if (read.status == ReadStatus::Interrupted) {
            lines.clear();
            continue;
        }
        if (read.status == ReadStatus::EndOfInput) {
            if (!lines.empty()) submit(join_lines(lines), true);
            out_.flush();
            return exit_status(reader);
        }
        if (lines.empty()) {
            std::string_view line = trim(read.text);
            if (line.empty()) continue;
            if (line.starts_with(':')) {
                reader.remember(line);
                if (!run_command(line)) {
                    out_.flush();
                    return exit_status(reader);
                }
                continue;
            }
        }
        lines.push_back(read.text);
        if (submit(join_lines(lines), false) == Submitted::Incomplete) continue;
        for (const std::string& entry : history_entries(lines)) reader.remember(entry);
        lines.clear();
    }
}

bool Repl::handle(std::string_view input) {
    std::string_view text = trim(input);
    if (text.starts_with(':')) return run_command(text);
    if (!text.empty()) submit(std::string(input), true);
    return true;
}

Repl::Submitted Repl::submit(const std::string& text, bool at_end) {
    try {
        return submit_unguarded(text, at_end);
    } catch (const std::exception& e) {
        // The interpreter reports script errors itself; this is a failure of imp.
        error(std::string("internal error (please report it): ") + e.what());
        return Submitted::Done;
    }
}

Repl::Submitted Repl::submit_unguarded(const std::string& text, bool at_end) {
    std::size_t bindings_before = state_->binding_count();
    Session::Outcome outcome = state_->session->submit(text);
    if (outcome.incomplete) {
        if (!at_end) return Submitted::Incomplete;
        // The input ends here: running it reports what is missing.
        RunResult result = interpreter().run_in_module(module(), kSessionName, text, true);
        print_errors(result.errors);
        return Submitted::Done;
    }
    if (!outcome.ok()) {
        print_errors(outcome.errors);
        return Submitted::Done;
    }
    print_errors(outcome.warnings);
    if (state_->binding_count() > bindings_before) replay_.push_back({false, text});
    if (outcome.value && !outcome.value->is_nil()) out_ << display_value(*outcome.value) << '\n';
    return Submitted::Done;
}

int Repl::exit_status(const LineReader& reader) const {
    // A person at a terminal saw each error as it came; a pipe's caller sees only this.
    return failed_ && !reader.interactive() ? 1 : 0;
}

void Repl::print_errors(const std::vector<Diagnostic>& errors) const {
    out_.flush();
    for (const Diagnostic& d : errors) failed_ = failed_ || d.severity == Severity::Error;
    interpreter().render(err_, errors, options_.diagnostics);
    err_.flush();
}

void Repl::error(std::string_view message) const {
    failed_ = true;
    out_.flush();
    err_ << "error: " << escape_control_characters(message) << '\n';
    err_.flush();
}

Completion Repl::complete(std::string_view before_cursor) const {
    CompletionSources sources;
    for (const Builtin* b : interpreter().builtins().list()) sources.names.push_back(b->name);
    for (const std::string& name : interpreter().binding_names(module())) sources.names.push_back(name);
    for (std::string_view k : keyword_names()) sources.names.emplace_back(k);
    sources.help_topics = help_topics(interpreter().builtins());
    return complete_input(before_cursor, sources);
}

// ---- Scripts

bool Repl::load(const std::string& path) {
    if (path == "-") {
        error("`:load` needs a file; standard input is where the session reads from");
        return false;
    }
    FileContents contents = read_source_file(path);
    if (!contents.text) {
        error("cannot read `" + path + "`: " + contents.error);
        return false;
    }
    std::string key = canonical(path);
    for (const Replay& r : replay_)
        if (r.is_load && canonical(r.text) == key) return reload();
    if (!import_script(*state_, path)) return false;
    replay_.push_back({true, path});
    return true;
}

Repl::Rebuilt Repl::rebuild() {
    Rebuilt rebuilt;
    std::unique_ptr<State> fresh = make_state();
    std::ostringstream muted;   // replayed inputs printed their output the first time
    for (const Replay& r : replay_) {
        if (r.is_load) {
            FileContents contents = read_source_file(r.text);
            if (!contents.text) {
                error("cannot read `" + r.text + "`: " + contents.error + "; the session is unchanged");
                return {};
            }
            if (!import_script(*fresh, r.text)) {
                error("`" + r.text + "` failed to load; the session is unchanged");
                return {};
            }
            rebuilt.kept.push_back(r);
            continue;
        }
        fresh->interpreter->set_output(muted);
        Session::Outcome outcome = fresh->session->submit(r.text);
        fresh->interpreter->set_output(out_);
        if (outcome.ok()) rebuilt.kept.push_back(r);
        else rebuilt.dropped.push_back({r.text, std::move(outcome.errors)});
    }
    rebuilt.state = std::move(fresh);
    return rebuilt;
}

void Repl::report_dropped(const Rebuilt& rebuilt) const {
    for (const Rebuilt::Dropped& d : rebuilt.dropped) {
        error("after the reload, this earlier input fails and was dropped: " + d.text);
        print_errors(d.errors);
    }
}

bool Repl::import_script(State& state, const std::string& path) {
    // An import runs the script as its own file (its imports relative to its folder)
    // and binds everything it defines here; a failed one is undone by the session.
    Session::Outcome outcome = state.session->import_file(path);
    out_.flush();
    if (outcome.ok()) {
        state.interpreter->render(err_, outcome.warnings, options_.diagnostics);
        return true;
    }
    failed_ = true;
    state.interpreter->render(err_, outcome.errors, options_.diagnostics);
    return false;
}

bool Repl::reload() {
    std::vector<std::string> scripts;
    for (const Replay& r : replay_)
        if (r.is_load) scripts.push_back(r.text);
    if (scripts.empty()) {
        error("nothing to reload: no script has been loaded (:load FILE)");
        return false;
    }
    Rebuilt rebuilt = rebuild();
    if (!rebuilt.state) return false;
    state_ = std::move(rebuilt.state);
    replay_ = std::move(rebuilt.kept);
    report_dropped(rebuilt);
    return true;
}

// ---- Commands

// In CommandId's order.
const Repl::Handler Repl::kHandlers[] = {
    &Repl::command_help, &Repl::command_load, &Repl::command_reload, &Repl::command_list,
    &Repl::command_ast,  &Repl::command_at,   &Repl::command_mesh,   &Repl::command_quit,
};

bool Repl::run_command(std::string_view line) {
    auto [name, arguments] = split_first_word(line);
    CommandLookup lookup = find_command(name.substr(1));
    if (!lookup.command) {
        if (!lookup.ambiguous.empty()) {
            std::string options;
            for (std::size_t i = 0; i < lookup.ambiguous.size(); ++i)
                options += (i == 0 ? ":" : i + 1 == lookup.ambiguous.size() ? " or :" : ", :") +
                           std::string(lookup.ambiguous[i]);
            error("`" + std::string(name) + "` could be " + options);
            return true;
        }
        std::vector<std::string> names;
        for (const Command& c : commands()) names.emplace_back(c.name);
        std::string message = "unknown command `" + std::string(name) + "`";
        if (auto near = nearest_name(name.substr(1), names)) message += "; did you mean `:" + *near + "`?";
        error(message + " (:help lists the commands)");
        return true;
    }
    const Command& command = *lookup.command;
    bool takes_arguments = !command.arguments.empty();
    if (!takes_arguments && !arguments.empty()) {
        error("`:" + std::string(command.name) + "` takes no arguments");
        return true;
    }
    static_assert(std::size(kHandlers) == static_cast<std::size_t>(CommandId::Quit) + 1);
    try {
        return (this->*kHandlers[static_cast<std::size_t>(command.id)])(arguments);
    } catch (const std::exception& e) {
        error(e.what());
    }
    return true;
}


bool Repl::command_quit(std::string_view) { return false; }

bool Repl::command_help(std::string_view topic) {
    const BuiltinRegistry& builtins = interpreter().builtins();
    if (topic.empty()) {
        out_ << help_overview(builtins);
        return true;
    }
    if (auto page = help_page(topic, builtins)) {
        out_ << *page;
        return true;
    }
    std::string name(topic);
    if (const Value* v = interpreter().lookup(module(), name)) {
        out_ << name << ": a " << v->type_name() << " bound in this session: " << describe_binding(*v) << '\n';
        return true;
    }
    std::vector<std::string> topics = help_topics(builtins);
    for (const std::string& bound : interpreter().binding_names(module())) topics.push_back(bound);
    std::string message = "no help for `" + name + "`";
    if (auto near = nearest_name(name, topics)) message += "; did you mean `" + *near + "`?";
    error(message + " (:help lists every topic)");
    return true;
}

bool Repl::command_load(std::string_view arguments) {
    std::vector<std::string> words = split_words(arguments);
    if (words.size() != 1) {
        error("`:load` needs one file: :load FILE");
        return true;
    }
    bool again = std::any_of(replay_.begin(), replay_.end(),
                             [&](const Replay& r) { return r.is_load && canonical(r.text) == canonical(words[0]); });
    if (again) {
        return command_reload({});
    }
    std::size_t before = state_->binding_count();
    if (!load(words[0])) return true;
    std::size_t added = state_->binding_count() - before;
    out_ << "loaded " << words[0] << ": " << count_text(added, "binding") << " added, "
         << state_->binding_count() << " in the session\n";
    return true;
}

bool Repl::command_reload(std::string_view) {
    if (!reload()) return true;
    std::size_t count = state_->binding_count();
    std::string scripts;
    for (const Replay& r : replay_)
        if (r.is_load) scripts += (scripts.empty() ? "" : ", ") + r.text;
    out_ << "reloaded " << scripts << ": " << count_text(count, "binding") << " in the session\n";
    return true;
}

bool Repl::command_list(std::string_view) {
    struct Row {
        std::string name, type, text;
    };
    std::vector<Row> rows;
    std::size_t name_width = 0, type_width = 0;
    for (const std::string& name : interpreter().binding_names(module())) {
        const Value* v = interpreter().lookup(module(), name);
        if (!v) continue;
        rows.push_back({name, std::string(v->type_name()), describe_binding(*v)});
        name_width = std::max(name_width, name.size());
        type_width = std::max(type_width, rows.back().type.size());
    }
    if (rows.empty()) {
        out_ << "no bindings yet\n";
        return true;
    }
    for (const Row& r : rows) {
        out_ << "  " << r.name << std::string(name_width + 2 - r.name.size(), ' ') << r.type
             << std::string(type_width + 2 - r.type.size(), ' ') << r.text << '\n';
    }
    return true;
}

bool Repl::command_ast(std::string_view text) {
    if (text.empty()) {
        error("`:ast` needs an expression or statement: :ast EXPR");
        return true;
    }
    std::vector<Diagnostic> errors;
    std::string tree = state_->session->ast(std::string(text), errors);
    if (!errors.empty()) {
        print_errors(errors);
        return true;
    }
    out_ << tree;
    if (!tree.empty() && tree.back() != '\n') out_ << '\n';
    return true;
}

std::optional<Shape> Repl::shape_of(std::string_view expression, std::string_view command) {
    EvalResult result = interpreter().evaluate(module(), "<" + std::string(command) + ">", std::string(expression));
    if (!result.ok()) {
        print_errors(result.errors);
        return std::nullopt;
    }
    Meshable m = meshable(*result.value);
    if (!m.shape)
        error("`:" + std::string(command) + "` needs a shape or a field; `" + std::string(expression) + "` is " +
              with_article(result.value->type_name()));
    return m.shape;
}

bool Repl::command_at(std::string_view arguments) {
    constexpr std::string_view usage = "`:at` needs a shape and a point: :at SHAPE x y z, or :at SHAPE [x, y, z]";
    PointSplit split = split_point(arguments);
    if (split.shape.empty() || split.point.empty()) {
        error(usage);
        return true;
    }
    glm::dvec3 p;
    for (std::size_t i = 0; i < split.point.size(); ++i) {
        EvalResult r = interpreter().evaluate(module(), "<at>", split.point[i]);
        if (!r.ok()) {
            print_errors(r.errors);
            return true;
        }
        if (split.point.size() == 1) {
            std::optional<glm::dvec3> v = r.value->to_vec3();
            if (!v) {
                error("the point must be a vector of three numbers; `" + split.point[i] + "` is " +
                      format_value(*r.value));
                return true;
            }
            p = *v;
        } else {
            if (!r.value->is_number()) {
                error(std::string("the point's ") + "xyz"[i] + " must be a number; `" + split.point[i] + "` is " +
                      with_article(r.value->type_name()));
                return true;
            }
            p[static_cast<int>(i)] = r.value->as_number();
        }
    }
    std::optional<Shape> shape = shape_of(split.shape, "at");
    if (!shape) return true;
    const PointReport report = point_report(*interpreter().tapes().tape_for(*shape), p);
    out_ << split.shape << " at " << vector_text(p) << '\n' << format_point_report(report);
    return true;
}

bool Repl::command_mesh(std::string_view arguments) {
    MeshSplit split = split_mesh(arguments);
    if (split.shape.empty()) {
        error("`:mesh` needs a shape, and may take a file to write: :mesh SHAPE [OUT] [options]");
        return true;
    }
    if (!options_.mesh) {
        error("meshing is not available here");
        return true;
    }
    std::optional<Shape> shape = shape_of(split.shape, "mesh");
    if (!shape) return true;
    // Without a file (nor -o among the options, nor --help), a binding meshes to
    // NAME.glb and any other expression to mesh.glb.
    const auto has = [&](std::initializer_list<std::string_view> names) {
        return std::any_of(split.options.begin(), split.options.end(), [&](const std::string& w) {
            return std::find(names.begin(), names.end(), std::string_view(w).substr(0, w.find('='))) != names.end();
        });
    };
    if (split.file.empty() && !has({"-o", "--output", "-h", "--help"}))
        split.file = (is_name(split.shape) ? split.shape : std::string("mesh")) + ".glb";
    std::vector<std::string> rest;
    if (!split.file.empty()) rest.push_back(split.file);
    rest.insert(rest.end(), split.options.begin(), split.options.end());
    out_.flush();
    // Ctrl-C stops the meshing, not the session.
    const CatchInterrupts interrupts;
    if (options_.mesh(*shape, rest, out_, err_) != 0) failed_ = true;
    err_.flush();
    return true;
}

// ---- History

std::vector<std::string> history_entries(const std::vector<std::string>& lines) {
    std::vector<std::string> entries;
    bool comments = std::any_of(lines.begin(), lines.end(), [](const std::string& l) { return has_comment(l); });
    if (lines.size() <= 1 || comments) {
        for (const std::string& l : lines)
            if (!trim(l).empty()) entries.push_back(l);
        return entries;
    }
    std::string joined;
    for (const std::string& l : lines) {
        std::string_view t = trim(l);
        if (t.empty()) continue;
        // "[1," and "2]" join as "[1, 2]"; "f(" and "1)" as "f(1)".
        bool tight = joined.empty() || joined.back() == '(' || joined.back() == '[' || t.front() == ')' ||
                     t.front() == ']';
        if (!tight) joined += ' ';
        joined += t;
    }
    entries.push_back(joined);
    return entries;
}

}  // namespace imp
