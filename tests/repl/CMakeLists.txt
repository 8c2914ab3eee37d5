# Tests for repl.
