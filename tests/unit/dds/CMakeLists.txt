# tests for tests/unit/dds
