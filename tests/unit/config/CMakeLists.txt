# tests for tests/unit/config
