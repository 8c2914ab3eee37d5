#!/usr/bin/env python3
r"""Runs one golden case and compares what imp does with what the case file expects.

    run_case.py IMP CASE_FILE [WORK_DIR]

imp runs in WORK_DIR (the case file's folder unless given), so that a case names its
script and the files it imports or reads by their plain names.

A case is one file, NAME.imp: the script, then a block of expectation lines at its end
(there the script keeps its own line numbers, which its diagnostics quote):

    # args: WORD...         the command line, instead of `run NAME.imp`; more `# args:`
                            lines continue it; `# args:` alone means no arguments
    # stdin: TEXT           a line of standard input (without any: none)
    # exit: N               the exit status (without it: 0)
    # expect: TEXT          a line of standard output
    # expect-error: TEXT    a line of standard error

TEXT is the rest of the line after the one space that follows the colon, byte for
byte: leading spaces count, and the line's newline is implied; `# expect:` alone is an
empty line. A line that cannot be written so (one holding a control character other
than tab, ending in white space, or not UTF-8, and a last line without a newline) is
written quoted, as `# expect-quoted: "..."`, `# expect-error-quoted:` or
`# stdin-quoted:`: a double-quoted string with the escapes \\ \" \n \r \t \e and \xHH
(a byte), whose newline, if it has one, is written as \n. A WORD is a run of
characters other than space, or such a quoted string (for a word with spaces, an
empty word, or one holding `"`, `\` or a control character).

The block is the run of such lines that ends the file; one anywhere else is an error.
unknown_name.imp, for one, ends so (its quoted source line begins with a space, its caret
line with three):

    # exit: 1
    # expect-error: unknown_name.imp:2:13: error: unknown name `radus`; did you mean `radius`?
    # expect-error:  2 | area = pi * radus * radius
    # expect-error:    |             ^~~~~

NAME.case takes the place of NAME.imp for a case that runs no script of its own (such
as `imp --version`, or one that runs another case's script with other arguments) or
whose script cannot hold a comment: it holds the block alone, after any lines of
notes, and a NAME.imp beside it is that case's input, not a case. binary_garbage.imp is
such an input (binary bytes with no final newline); scripts that are text apart from a
few odd bytes (control characters, invalid UTF-8) carry their block. deep_nesting.case
runs a script that the build generates, in the folder it is generated in. Scripts named
lib_*.imp are imported by other cases and are not cases.

NAME.repl is a REPL session, written as a .case is: its `# stdin:` lines are the lines
typed (piped, so there is no prompt and no line editing), and its command line, unless
`# args:` gives one, is `repl`. It runs in a scratch copy of WORK_DIR, so that files the
session writes (`:mesh`'s) are not left behind.

With IMP_GOLDEN_UPDATE=1 in the environment the block is rewritten from this run
(exit status and output; the script, `# args:` and `# stdin:` lines are kept).
"""
import difflib
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from case_file import Case, CaseError, block_lines  # noqa: E402

# Under AddressSanitizer, an exception thrown on imp's own large stack (a script's deep
# recursion runs there) makes the runtime warn once that it cannot clean up a stack
# that size; the warning and its two lines of advice are the runtime's, not imp's.
ASAN_WARNING = re.compile(rb"==[0-9]*==WARNING: ASan is ignoring requested __asan_handle_no_return.*\n")
ASAN_ADVICE = (b"False positive error reports may follow\n",
               b"For details see https://github.com/google/sanitizers/issues/189\n")
SHOWN_DIFF_LINES = 80


def without_asan_warning(stderr):
    if not ASAN_WARNING.search(stderr):
        return stderr
    lines = stderr.splitlines(keepends=True)
    return b"".join(line for line in lines if not ASAN_WARNING.fullmatch(line) and line not in ASAN_ADVICE)


def run(imp, case, args, work_dir):
    done = subprocess.run([imp.encode()] + args, cwd=work_dir, input=case.stdin, capture_output=True)
    code = done.returncode if done.returncode >= 0 else 128 - done.returncode
    return code, done.stdout, without_asan_warning(done.stderr)


def run_session(imp, case, work_dir):
    """Runs a REPL session in a scratch copy of work_dir, removed after."""
    args = case.args if case.args is not None else [b"repl"]
    with tempfile.TemporaryDirectory() as scratch:
        copy = os.path.join(scratch, "run")
        shutil.copytree(work_dir, copy, symlinks=True)
        return run(imp, case, args, copy)


def report_difference(name, what, key, expected, actual):
    """Prints a unified diff of the two texts, each line spelt as the block spells it."""
    print(f"golden case {name}: {what} differs (-expected +actual):")
    diff = list(difflib.unified_diff([line.decode("utf-8") for line in block_lines(key, expected)],
                                     [line.decode("utf-8") for line in block_lines(key, actual)],
                                     "expected", "actual", lineterm=""))
    for line in diff[:SHOWN_DIFF_LINES]:
        print(line)
    if len(diff) > SHOWN_DIFF_LINES:
        print(f"... {len(diff) - SHOWN_DIFF_LINES} more diff lines")


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit("usage: run_case.py IMP CASE_FILE [WORK_DIR]")
    imp, path = sys.argv[1], sys.argv[2]
    work_dir = sys.argv[3] if len(sys.argv) == 4 else os.path.dirname(os.path.abspath(path))
    name = os.path.splitext(os.path.basename(path))[0]
    try:
        case = Case(path)
    except (CaseError, OSError) as error:
        sys.exit(f"golden case {name}: {error}")

    if path.endswith(".repl"):
        code, stdout, stderr = run_session(imp, case, work_dir)
    else:
        args = case.args if case.args is not None else [b"run", f"{name}.imp".encode()]
        code, stdout, stderr = run(imp, case, args, work_dir)
    if os.environ.get("IMP_GOLDEN_UPDATE") == "1":
        case.write(code, stdout, stderr)
        return 0

    ok = True
    if code != case.exit:
        print(f"golden case {name}: exit status {code}, expected {case.exit}")
        ok = False
    for what, key, expected, actual in (("standard output", "expect", case.stdout, stdout),
                                        ("standard error", "expect-error", case.stderr, stderr)):
        if expected != actual:
            report_difference(name, what, key, expected, actual)
            ok = False
    if not ok:
        print(f"(expectations in {path}; IMP_GOLDEN_UPDATE=1 rewrites them from this run)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
