# Golden tests: each case is one file, tests/golden/<case>.imp (a script with its
# expectation block at the end) or <case>.case (the block alone, for a case without a
# script of its own or whose script cannot hold comments). run_case.py runs imp as
# the block says and compares stdout, stderr and the exit status; its header
# describes the format. To refresh expectations after a deliberate change:
# IMP_GOLDEN_UPDATE=1 ctest -R golden, then review the diff.

find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter)
# The interpreter itself rather than a launcher in front of it (such as a version
# manager's shim), which can take longer to start than a case takes to run.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sys; print(sys.executable)"
                OUTPUT_VARIABLE golden_python OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
set(golden_runner ${CMAKE_CURRENT_SOURCE_DIR}/run_case.py)
# The REPL's transcripts (tests/repl) run with them too.
set(golden_python ${golden_python} PARENT_SCOPE)
set(golden_runner ${golden_runner} PARENT_SCOPE)

function(add_golden_case name case_file work_dir)
  add_test(NAME golden.${name}
           COMMAND ${golden_python} ${golden_runner} $<TARGET_FILE:imp> ${case_file} ${work_dir})
endfunction()

# A case is named by its .case file or else its script.
file(GLOB golden_files CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.imp ${CMAKE_CURRENT_SOURCE_DIR}/*.case)
set(golden_cases "")
foreach(file IN LISTS golden_files)
  get_filename_component(name ${file} NAME_WE)
  list(APPEND golden_cases ${name})
endforeach()
list(REMOVE_DUPLICATES golden_cases)
# Scripts that other cases import or read, not cases of their own.
list(FILTER golden_cases EXCLUDE REGEX "^lib_")
# Its script is generated, below.
list(REMOVE_ITEM golden_cases deep_nesting)

foreach(name IN LISTS golden_cases)
  set(case_file ${CMAKE_CURRENT_SOURCE_DIR}/${name}.case)
  if(NOT EXISTS ${case_file})
    set(case_file ${CMAKE_CURRENT_SOURCE_DIR}/${name}.imp)
  endif()
  add_golden_case(${name} ${case_file} ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

# 200,000 nested parentheses: generated rather than stored, and run where it is
# generated; deep_nesting.case holds its expectations.
set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
string(REPEAT "(" 200000 open)
string(REPEAT ")" 200000 close)
file(WRITE ${generated}/deep_nesting.imp "a = ${open}1${close}\n")
add_golden_case(deep_nesting ${CMAKE_CURRENT_SOURCE_DIR}/deep_nesting.case ${generated})

# The runner's own checks: the format's parsing and spelling, and its failure report.
add_test(NAME golden_runner.case_file
         COMMAND ${golden_python} ${CMAKE_CURRENT_SOURCE_DIR}/case_file_test.py)
