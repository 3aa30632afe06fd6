# Warnings live in an INTERFACE target that every project target links PRIVATE-ly,
# so they never leak to consumers and are never set globally.
add_library(vtt_warnings INTERFACE)
add_library(vtt::warnings ALIAS vtt_warnings)
target_compile_options(vtt_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference
  -Wimplicit-fallthrough>)
