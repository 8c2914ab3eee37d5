# Tests for mesh.
