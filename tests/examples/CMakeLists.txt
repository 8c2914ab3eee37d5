# Tests for examples.
