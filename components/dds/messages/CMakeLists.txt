# Plain message structs (header-only contract), their names, and edge validation.
vtt_add_library(messages
  SOURCES
    validate.cpp
    wire_checks.cpp)
