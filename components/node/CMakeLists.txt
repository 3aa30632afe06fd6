# What every node process shares and what its peers (the other nodes, the tools, the tests) need
# to know about it: wire time, and one header per node's interface (its topics and status keys),
# so that no node includes another node's headers and no tool includes a node's internals.
vtt_add_library(node_runtime
  SOURCES
    wire_time.cpp
  PUBLIC_LIBS vtt::messages)
