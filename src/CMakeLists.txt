# base (memory budget) under everything; then pipeline order: source -> scan (tokens) -> parse (AST) -> eval (values) and field
# (expression graph, shapes) -> tape -> query / mesh -> export, then the CLI and REPL.
add_subdirectory(base)
add_subdirectory(source)
add_subdirectory(scan)
add_subdirectory(parse)
add_subdirectory(field)
add_subdirectory(tape)
add_subdirectory(query)
add_subdirectory(eval)
add_subdirectory(mesh)
add_subdirectory(export)
add_subdirectory(repl)
add_subdirectory(cli)
