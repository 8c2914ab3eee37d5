# libFuzzer targets (IMP_FUZZ=ON, Clang): each links libFuzzer's main. scripts/fuzz
# builds and runs them; docs/reliability.md says what each covers.
function(add_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

add_fuzz_target(parse_fuzz imp_parse)
add_fuzz_target(run_fuzz imp_eval imp_tape)
add_fuzz_target(repl_fuzz imp_repl)
add_fuzz_target(mesh_fuzz imp_eval imp_app)
