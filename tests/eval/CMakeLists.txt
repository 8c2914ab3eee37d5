# Tests for eval.
