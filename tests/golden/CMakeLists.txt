# Golden tests: run the imp executable on tests/golden/<case>.imp (or with the
# arguments in <case>.args) and compare stdout, stderr and the exit status with the
# files beside it. See run_case.sh. To refresh expectations after a deliberate
# change: IMP_GOLDEN_UPDATE=1 ctest -R golden, then review the diff.

set(golden_runner ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh)

function(add_golden_case name work_dir)
  add_test(NAME golden.${name}
           COMMAND bash ${golden_runner} $<TARGET_FILE:imp> ${CMAKE_CURRENT_SOURCE_DIR} ${work_dir} ${name})
endfunction()

# Every case is named by its expected-status file, its .args file or its script.
file(GLOB golden_files CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.imp ${CMAKE_CURRENT_SOURCE_DIR}/*.args)
set(golden_cases "")
foreach(file IN LISTS golden_files)
  get_filename_component(name ${file} NAME_WE)
  list(APPEND golden_cases ${name})
endforeach()
list(REMOVE_DUPLICATES golden_cases)
# Scripts that other cases import or read, not cases of their own.
list(FILTER golden_cases EXCLUDE REGEX "^lib_")

foreach(name IN LISTS golden_cases)
  add_golden_case(${name} ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

# 200,000 nested parentheses: generated rather than stored.
set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
string(REPEAT "(" 200000 open)
string(REPEAT ")" 200000 close)
file(WRITE ${generated}/deep_nesting.imp "a = ${open}1${close}\n")
add_golden_case(deep_nesting ${generated})

# The one-file case format's runner (run_case.py) and its own checks: the format's
# parsing and spelling, and its failure report.
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter)
# The interpreter itself rather than a launcher in front of it (such as a version
# manager's shim), which can take longer to start than a case takes to run.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sys; print(sys.executable)"
                OUTPUT_VARIABLE golden_python OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
add_test(NAME golden_runner.case_file
         COMMAND ${golden_python} ${CMAKE_CURRENT_SOURCE_DIR}/case_file_test.py)
