# What makes ROS 2 tools see vtt as ROS 2 nodes, without depending on ROS 2, by layer:
#   interfaces/  below the transport (vtt::dds links it for the USER_DATA type hash): .msg texts
#                (embedded at build time), specs, rosbag2 schemas, type hashes, CDR decoding
#   mcap/        the MCAP file format, no DDS
#   graph/, bridge/, bag/  above the transport: node graph, raw endpoints, rosbag2
find_package(OpenSSL REQUIRED COMPONENTS Crypto GLOBAL)

# One entry per type of idl/CMakeLists.txt: vtt_msgs from idl/vtt_msgs/msg, the standard types
# from the unmodified upstream copies in idl/ros2_reference.
set(_vtt_msg_entries "")
set(_vtt_msg_files "")
foreach(type IN LISTS VTT_IDL_TYPES)
  string(REPLACE "/" ";" parts "${type}")
  list(GET parts 0 pkg)
  list(GET parts 2 name)
  if(pkg STREQUAL "vtt_msgs")
    set(file "${VTT_IDL_ROOT}/vtt_msgs/msg/${name}.msg")
  else()
    set(file "${VTT_IDL_ROOT}/ros2_reference/${pkg}/msg/${name}.msg")
  endif()
  list(APPEND _vtt_msg_entries "${type}=${file}")
  list(APPEND _vtt_msg_files "${file}")
endforeach()
list(LENGTH _vtt_msg_files _vtt_msg_count)
set(_vtt_msg_cpp "${CMAKE_CURRENT_BINARY_DIR}/generated/message_definitions_data.cpp")
string(REPLACE ";" "|" _vtt_msg_entries_arg "${_vtt_msg_entries}")  # "|": no list escaping
add_custom_command(
  OUTPUT "${_vtt_msg_cpp}"
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${_vtt_msg_cpp}" "-DENTRIES=${_vtt_msg_entries_arg}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/interfaces/embed_msg_definitions.cmake"
  DEPENDS ${_vtt_msg_files} "${CMAKE_CURRENT_SOURCE_DIR}/interfaces/embed_msg_definitions.cmake"
  COMMENT "Embedding ${_vtt_msg_count} .msg definitions"
  VERBATIM)

vtt_add_library(ros2
  SOURCES
    "${_vtt_msg_cpp}"
    interfaces/message_definitions.cpp
    interfaces/msg_spec.cpp
    interfaces/type_registry.cpp
    interfaces/sha256.cpp
    interfaces/type_hash.cpp
    interfaces/dynamic_message.cpp
    interfaces/message_format.cpp
  PRIVATE_LIBS OpenSSL::Crypto)

# vtt::ros2_mcap: MCAP files written and checked from the MCAP specification (no DDS, no ROS);
# zstd chunks (rosbag2's default compression) through libzstd.
find_package(zstd CONFIG REQUIRED GLOBAL)
vtt_add_library(ros2_mcap
  SOURCES
    mcap/crc32.cpp
    mcap/records.cpp
    mcap/chunk_compression.cpp
    mcap/mcap_writer.cpp
    mcap/mcap_reader.cpp
  PRIVATE_LIBS zstd::libzstd_shared)

# vtt::ros2_bag: rosbag2's MCAP layout over vtt::ros2_mcap (schemas, channels, QoS metadata).
vtt_add_library(ros2_bag
  SOURCES
    bag/qos_yaml.cpp
    bag/rosbag2_writer.cpp
  PUBLIC_LIBS vtt::ros2 vtt::ros2_mcap vtt::dds_transport
  PRIVATE_LIBS yaml-cpp)

# vtt::ros2_graph: ros_discovery_info and /rosout for a node, and the ROS 2 view of the DDS graph.
vtt_add_library(ros2_graph
  SOURCES
    graph/node_graph.cpp
    graph/rosout_log.cpp
    graph/ros_graph.cpp
  PUBLIC_LIBS vtt::dds vtt::ros2 vtt::config)

# vtt::ros2_bridge: readers/writers chosen by ROS type name, carrying CDR bytes (bag, vtt_ros).
vtt_add_library(ros2_bridge SOURCES bridge/raw_endpoints.cpp PUBLIC_LIBS vtt::dds)
