# Tests for export.
