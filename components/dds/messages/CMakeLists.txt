# Plain message structs (header-only contract, generated from the .msg files), their names, and
# edge validation.
vtt_generate_message_code(BACKEND plain TARGET vtt_messages_generated OUT_DIR generated_dir
  OUT_SOURCE generated_source)
vtt_add_library(messages
  SOURCES
    validate.cpp
    wire_checks.cpp)
add_dependencies(vtt_messages vtt_messages_generated)
target_include_directories(vtt_messages PUBLIC $<BUILD_INTERFACE:${generated_dir}>)
# Installed next to the hand-written headers (tools/cmake/VttInstall.cmake).
set(VTT_MESSAGES_GENERATED_DIR "${generated_dir}" CACHE INTERNAL "generated plain message headers")
