# Tests for query.
