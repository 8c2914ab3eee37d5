#include "repl/commands.hpp"

#include <array>

namespace imp {

namespace {

constexpr std::array kCommands = {
    Command{CommandId::Help, "help", "[topic]",
            "list the commands and every builtin; :help NAME explains one",
            "A topic is a builtin (`:help sphere`), a command (`:help :at`) or a category "
            "(`:help shapes`).",
            ArgumentKind::Topic},
    Command{CommandId::Load, "load", "FILE",
            "run a script; its bindings join the session",
            "The script runs in the session's scope, so its bindings are available afterwards. "
            "If it fails, the session is left as it was.",
            ArgumentKind::File},
    Command{CommandId::Reload, "reload", "",
            "load the last loaded script again",
            "The script's bindings are replaced by the ones it makes now; bindings typed at the "
            "prompt are kept.",
            ArgumentKind::None},
    Command{CommandId::List, "list", "",
            "the session's bindings, with their types",
            "", ArgumentKind::None},
    Command{CommandId::Ast, "ast", "EXPR",
            "the syntax tree of an expression or statement",
            "Printed as S-expressions, which make precedence visible: `:ast a | b & c` prints "
            "(| a (& b c)).",
            ArgumentKind::Expression},
    Command{CommandId::At, "at", "SHAPE x y z",
            "value, gradient, normal and curvatures of a shape at a point",
            "SHAPE is a bound name or any expression giving a shape or field. Curvatures are "
            "those of the level set through the point: mean H, Gaussian K, and the principal "
            "curvatures k1 >= k2.",
            ArgumentKind::Expression},
    Command{CommandId::Mesh, "mesh", "SHAPE [OUT] [options]",
            "mesh a shape and write it, with the options of `imp mesh`",
            "SHAPE is a bound name or any expression giving a shape or field, spaces and all; "
            "OUT is the file to write (.glb, .gltf, .obj, .ply, .stl; quote a name with spaces), "
            "by default NAME.glb for a bound name and mesh.glb otherwise. The options, from the "
            "first word starting with --, are exactly those of `imp mesh`; `:mesh SHAPE --help` "
            "lists them.",
            ArgumentKind::MeshArguments},
    Command{CommandId::Quit, "quit", "",
            "leave the REPL (so does Ctrl-D)",
            "", ArgumentKind::None},
};

}  // namespace

std::span<const Command> commands() { return kCommands; }

CommandLookup find_command(std::string_view name) {
    CommandLookup lookup;
    if (name.empty()) return lookup;
    for (const Command& c : kCommands) {
        if (c.name == name) {
            lookup.command = &c;
            lookup.ambiguous.clear();
            return lookup;
        }
        if (c.name.starts_with(name)) lookup.ambiguous.push_back(c.name);
    }
    if (lookup.ambiguous.size() == 1) {
        for (const Command& c : kCommands)
            if (c.name == lookup.ambiguous.front()) lookup.command = &c;
        lookup.ambiguous.clear();
    }
    return lookup;
}

std::string command_usage(const Command& command) {
    std::string usage = ":" + std::string(command.name);
    if (!command.arguments.empty()) usage += " " + std::string(command.arguments);
    return usage;
}

}  // namespace imp
