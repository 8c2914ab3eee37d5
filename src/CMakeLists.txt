# In dependency order (docs/architecture.md draws it): base under everything; the
# text side (source, scan, parse) and the field side (field, tape, query) meet in
# eval; mesh and export build on the field side; app (the mesh job) on both; the REPL
# and the CLI are front ends on top.
add_subdirectory(base)
add_subdirectory(source)
add_subdirectory(scan)
add_subdirectory(parse)
add_subdirectory(field)
add_subdirectory(tape)
add_subdirectory(query)
add_subdirectory(eval)
add_subdirectory(mesh)
add_subdirectory(color)
add_subdirectory(export)
add_subdirectory(app)
add_subdirectory(repl)
add_subdirectory(cli)
