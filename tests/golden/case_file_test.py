#!/usr/bin/env python3
"""Checks of the golden case format (case_file.py) and of run_case.py's report, with
/bin/sh standing in for imp so that they do not depend on it."""
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from case_file import Case, CaseError, args_line, block_lines  # noqa: E402
from run_case import without_asan_warning  # noqa: E402


class CaseFileTest(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.path = os.path.join(self.folder.name, "a_case.imp")

    def tearDown(self):
        self.folder.cleanup()

    def case(self, data):
        with open(self.path, "wb") as f:
            f.write(data)
        return Case(self.path)

    def test_the_block_at_the_end_is_read_byte_for_byte(self):
        case = self.case(b"x = 1\n\n# exit: 3\n# expect:   two leading spaces\n# expect:\n"
                         b"# expect-error: a\tb\n")
        self.assertEqual(case.exit, 3)
        self.assertEqual(case.stdout, b"  two leading spaces\n\n")
        self.assertEqual(case.stderr, b"a\tb\n")
        self.assertIsNone(case.args)
        self.assertEqual(case.before_block, b"x = 1\n\n")

    def test_odd_lines_are_quoted_and_read_back(self):
        odd = (b"\x1b[1merror:\x1b[0m `x`\n", b"trailing space \n", b"caf\xe9\n", b"\xc2\x9b csi\n",
               b'"a quote" and \\ a backslash\r\n', b"no newline at the end")
        for text in odd:
            with self.subTest(text=text):
                lines = block_lines("expect-error", text)
                self.assertEqual(len(lines), 1)
                self.assertTrue(lines[0].startswith(b'# expect-error-quoted: "'), lines[0])
                self.assertEqual(self.case(b"\n".join(lines) + b"\n").stderr, text)

    def test_plain_lines_are_written_as_they_are(self):
        self.assertEqual(block_lines("expect", b" 2 | b = 1 + nope\n\n\xc3\xa9\n"),
                         [b"# expect:  2 | b = 1 + nope", b"# expect:", b"# expect: \xc3\xa9"])

    def test_args_hold_spaces_empty_words_and_controls(self):
        words = [b"eval", b"-e", b"1 + 2", b"", b'"text"', b"out\x1b[31m.gl", b"-D", b"size=[1, 2]"]
        line = args_line(words)
        self.assertEqual(line, b'# args: eval -e "1 + 2" "" "\\"text\\"" "out\\e[31m.gl" -D "size=[1, 2]"')
        self.assertEqual(self.case(line + b"\n").args, words)
        self.assertEqual(self.case(b"# args:\n").args, [])
        self.assertEqual(self.case(b"# args: run\n# args: -\n").args, [b"run", b"-"])

    def test_stdin_lines_make_the_input(self):
        self.assertEqual(self.case(b"# args: run -\n# stdin: print(1)\n# stdin-quoted: \"x\"\n").stdin,
                         b"print(1)\nx")

    def test_mistakes_in_a_block_are_errors(self):
        mistakes = {
            b"# expect: early\nx = 1\n# exit: 1\n": "outside the block",
            b"x = 1\n# expcet: 2\n# exit: 1\n": "unknown expectation line",
            b"# exit: one\n": "one number",
            b"# exit: 1\n# exit: 2\n": "one number",
            b'# expect-quoted: "a\\q"\n': "unknown escape",
            b'# expect-quoted: "a" b\n': 'one "..." string',
            b"# args: a\\b\n": "quote the whole word",
            b"# expect: no newline": "end the file with a newline",
        }
        for data, message in mistakes.items():
            with self.subTest(data=data):
                with self.assertRaisesRegex(CaseError, message):
                    self.case(data)

    def test_update_keeps_the_script_and_inputs(self):
        case = self.case(b"x = 1\n\n# args: run -\n# stdin: 1\n# expect: old\n")
        case.write(2, b"new\n", b"\x1b[0m\n")
        with open(self.path, "rb") as f:
            self.assertEqual(f.read(), b'x = 1\n\n# args: run -\n# stdin: 1\n# exit: 2\n# expect: new\n'
                                       b'# expect-error-quoted: "\\e[0m\\n"\n')
        self.case(b"y = 2\n").write(0, b"out\n", b"")
        with open(self.path, "rb") as f:
            self.assertEqual(f.read(), b"y = 2\n\n# expect: out\n")


class RunnerTest(unittest.TestCase):
    def run_case(self, data):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "sh_case.case")
            with open(path, "wb") as f:
                f.write(data)
            return subprocess.run([sys.executable, os.path.join(HERE, "run_case.py"), "/bin/sh", path],
                                  capture_output=True, text=True)

    def test_a_case_that_holds_passes(self):
        done = self.run_case(b"# args: -c \"printf 'a\\\\n  b\\\\n'; echo oops >&2; exit 4\"\n"
                             b"# exit: 4\n# expect: a\n# expect:   b\n# expect-error: oops\n")
        self.assertEqual((done.returncode, done.stdout), (0, ""))

    def test_a_difference_is_shown_as_a_diff_of_block_lines(self):
        done = self.run_case(b"# args: -c \"printf 'a\\\\nc\\\\n'\"\n# expect: a\n# expect: b\n")
        self.assertEqual(done.returncode, 1)
        self.assertIn("standard output differs", done.stdout)
        self.assertIn("-# expect: b\n+# expect: c\n", done.stdout)

    def test_a_wrong_status_is_reported(self):
        done = self.run_case(b"# args: -c \"exit 3\"\n")
        self.assertEqual(done.returncode, 1)
        self.assertIn("exit status 3, expected 0", done.stdout)

    def test_a_session_runs_repl_in_a_scratch_copy_of_its_folder(self):
        # /bin/sh runs the folder's file `repl`, which reads a line and writes a file.
        with tempfile.TemporaryDirectory() as folder:
            for name, data in (("repl", b"read line; echo \"got $line\"; echo x > written; cat note\n"),
                               ("note", b"from the folder\n"),
                               ("session.repl", b"# stdin: hello\n# expect: got hello\n# expect: from the folder\n")):
                with open(os.path.join(folder, name), "wb") as f:
                    f.write(data)
            done = subprocess.run([sys.executable, os.path.join(HERE, "run_case.py"), "/bin/sh",
                                   os.path.join(folder, "session.repl")], capture_output=True, text=True)
            self.assertEqual((done.returncode, done.stdout, done.stderr), (0, "", ""))
            self.assertEqual(sorted(os.listdir(folder)), ["note", "repl", "session.repl"])

    def test_the_sanitizer_warning_on_a_large_stack_is_dropped(self):
        stderr = (b"a.imp:1:1: error: too deep\n"
                  b"==123==WARNING: ASan is ignoring requested __asan_handle_no_return: stack type: default\n"
                  b"False positive error reports may follow\n"
                  b"For details see https://github.com/google/sanitizers/issues/189\n"
                  b" 1 | f(1)\n")
        self.assertEqual(without_asan_warning(stderr), b"a.imp:1:1: error: too deep\n 1 | f(1)\n")
        advice_alone = b"False positive error reports may follow\n"
        self.assertEqual(without_asan_warning(advice_alone), advice_alone)


if __name__ == "__main__":
    unittest.main()
