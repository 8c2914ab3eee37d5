# Tests for scan.
