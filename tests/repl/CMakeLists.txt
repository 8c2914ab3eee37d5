# REPL tests: unit tests of its parts and of piped sessions (GoogleTest), golden
# transcripts of `imp repl` fed from files, and an interactive session under tmux.
add_executable(repl_tests
  session_test.cpp
  commands_test.cpp
  load_test.cpp
  completion_test.cpp
  text_test.cpp
  point_report_test.cpp
  loop_test.cpp
)
target_link_libraries(repl_tests PRIVATE imp_repl GTest::gtest_main)
gtest_discover_tests(repl_tests)

# The transcripts and the tmux session drive the real `imp` executable.
if(TARGET imp)
  file(GLOB repl_golden_inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/golden/*.in)
  foreach(input IN LISTS repl_golden_inputs)
    get_filename_component(name ${input} NAME_WE)
    add_test(NAME repl.golden.${name}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.sh $<TARGET_FILE:imp>
              ${CMAKE_CURRENT_SOURCE_DIR}/golden ${name})
  endforeach()

  add_test(NAME repl.tmux_session
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tmux_session.sh $<TARGET_FILE:imp>)
  set_tests_properties(repl.tmux_session PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  add_test(NAME repl.history_file_safety
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/history_file_safety.sh $<TARGET_FILE:imp>)
  set_tests_properties(repl.history_file_safety PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()
