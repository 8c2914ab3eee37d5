# Tests for field.
