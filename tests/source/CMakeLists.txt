# Tests for source.
