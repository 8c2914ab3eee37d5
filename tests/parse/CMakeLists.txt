# Tests for parse.
