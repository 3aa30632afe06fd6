# tests for tests/integration
