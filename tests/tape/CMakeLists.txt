# Tests for tape.
