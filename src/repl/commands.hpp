#pragma once
// The REPL's commands (`:help`, `:load`, ...), described in one table that :help
// prints, Tab completes and the REPL dispatches on.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace imp {

enum class CommandId { Help, Load, Reload, List, Ast, At, Mesh, Quit };

// What the words after a command are, for Tab completion.
enum class ArgumentKind { None, Topic, File, Name, Expression, MeshArguments };

struct Command {
    CommandId id;
    std::string_view name;        // without the colon
    std::string_view arguments;   // "NAME x y z", as :help shows it
    std::string_view summary;     // one line
    std::string_view details;     // what :help :name adds
    ArgumentKind argument_kind;
};

std::span<const Command> commands();

// A command by its name or by a prefix only it has (`:q` is `:quit`). The name is
// given without the colon.
struct CommandLookup {
    const Command* command = nullptr;            // found
    std::vector<std::string_view> ambiguous;    // the commands a short prefix could mean
};
CommandLookup find_command(std::string_view name);

// ":at NAME x y z": a command's usage line.
std::string command_usage(const Command& command);

}  // namespace imp
