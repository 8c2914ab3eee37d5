# Tests for golden.
