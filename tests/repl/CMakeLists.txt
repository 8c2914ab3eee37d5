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
  # One file per transcript, golden/NAME.repl, run by the golden tests' runner
  # (tests/golden/run_case.py, whose header describes the format).
  file(GLOB repl_golden_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/golden/*.repl)
  foreach(case_file IN LISTS repl_golden_cases)
    get_filename_component(name ${case_file} NAME_WE)
    add_test(NAME repl.golden.${name} COMMAND ${golden_python} ${golden_runner} $<TARGET_FILE:imp> ${case_file})
  endforeach()

  add_test(NAME repl.tmux_session
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tmux_session.sh $<TARGET_FILE:imp>)
  set_tests_properties(repl.tmux_session PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  add_test(NAME repl.history_file_safety
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/history_file_safety.sh $<TARGET_FILE:imp>)
  set_tests_properties(repl.history_file_safety PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()
