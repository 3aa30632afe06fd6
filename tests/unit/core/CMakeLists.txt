# tests for tests/unit/core
