# Waiting for files to change, and for SIGINT or SIGTERM (imp view, imp mesh --watch).
add_library(imp_watch file_watcher.cpp stop_signal.cpp)
target_include_directories(imp_watch PUBLIC ${PROJECT_SOURCE_DIR}/src)

# The `imp` command: main.cpp sets up the app, each subcommand has its own file.
add_executable(imp
  main.cpp
  common.cpp
  limits.cpp
  run.cpp
  check.cpp
  eval.cpp
  mesh.cpp
  repl.cpp
  script_shape.cpp
  script_mesh_run.cpp
  mesh_watch.cpp
  live_server_module.cpp
  view.cpp
  params.cpp
  parameters_json.cpp
)
# imp view serves the viewer with cpp-httplib, from a module that only it loads
# (live_server.hpp says why); the source tree's viewer is its fallback when the
# program runs from the build folder, where the module lies beside it.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_library(imp_live_server MODULE live_server.cpp)
set_target_properties(imp_live_server PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(imp_live_server PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(imp_live_server PRIVATE PkgConfig::HTTPLIB fmt::fmt nlohmann_json::nlohmann_json glm::glm)
target_link_libraries(imp PRIVATE imp_eval imp_repl imp_app imp_watch CLI11::CLI11 nlohmann_json::nlohmann_json
                      ${CMAKE_DL_LIBS})
add_dependencies(imp imp_live_server)
target_compile_definitions(imp PRIVATE IMP_VERSION="${PROJECT_VERSION}"
                           IMP_SOURCE_VIEWER_DIR="${PROJECT_SOURCE_DIR}/docs/viewer"
                           IMP_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}")

# Installed: the program, its man page (help2man, from the help texts), and bash and
# zsh completions.
install(TARGETS imp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS imp_live_server LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/imp)
find_program(IMP_HELP2MAN help2man)
if(IMP_HELP2MAN)
  set(imp_man_page ${CMAKE_CURRENT_BINARY_DIR}/imp.1)
  add_custom_command(OUTPUT ${imp_man_page}
    COMMAND ${CMAKE_COMMAND} -DIMP=$<TARGET_FILE:imp> -DHELP2MAN=${IMP_HELP2MAN}
            -DSECTIONS=${CMAKE_CURRENT_SOURCE_DIR}/man/sections.h2m -DOUT=${imp_man_page}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/man/man_page.cmake
    DEPENDS imp man/man_page.cmake man/sections.h2m
    COMMENT "Writing the man page"
    VERBATIM)
  add_custom_target(imp_man_page ALL DEPENDS ${imp_man_page})
  install(FILES ${imp_man_page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(WARNING "help2man was not found, so there is no man page to install (scripts/bootstrap installs it)")
endif()
install(FILES completions/imp.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME imp)
install(FILES completions/_imp DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions)
