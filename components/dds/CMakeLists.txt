add_subdirectory(messages)  # plain structs + validate(); vendor type support below (msgs work)
add_subdirectory(fastdds/types)
add_subdirectory(cyclonedds/types)
# transport: vendor-neutral API, fastdds/ and cyclonedds/ backends
#
#   vtt::dds_transport   vendor-neutral pieces with no vendor dependency: vendor choice, QoS
#                        profiles (YAML), topic names, events, the backend port interfaces
#   vtt::dds_fastdds     Fast DDS 2.9 backend (private: fastrtps + generated types)
#   vtt::dds_cyclonedds  Cyclone DDS 0.10 backend (private: ddsc + generated types)
#   vtt::dds             what nodes link: Participant, Writer<T>, Reader<T> on either vendor;
#                        serialize/deserialize (CDR bytes, transport/cdr.hpp); DdsGraph

vtt_add_library(dds_transport
  SOURCES
    transport/callback_guard.cpp
    transport/command_line.cpp
    transport/guid.cpp
    transport/participant_options.cpp
    transport/qos_policy_name.cpp
    transport/qos_profile.cpp
    transport/qos_profiles.cpp
    transport/topic_name.cpp
    transport/type_name_check.cpp
    transport/vendor.cpp
  PUBLIC_LIBS vtt::config vtt::messages)

vtt_add_library(dds_fastdds
  SOURCES
    fastdds/fastdds_endpoints.cpp
    fastdds/fastdds_participant.cpp
    fastdds/fastdds_qos.cpp
    fastdds/fastdds_reader_listener.cpp
    fastdds/fastdds_writer_listener.cpp
  PUBLIC_LIBS vtt::dds_transport
  PRIVATE_LIBS vtt::dds_fastdds_types fastrtps fastcdr)

vtt_add_library(dds_cyclonedds
  SOURCES
    cyclonedds/cyclonedds_domain.cpp
    cyclonedds/cyclonedds_endpoints.cpp
    cyclonedds/cyclonedds_graph.cpp  # DdsGraph (transport/dds_graph.hpp): builtin topics
    cyclonedds/cyclonedds_participant.cpp
    cyclonedds/cyclonedds_qos.cpp
    cyclonedds/cyclonedds_reader_listener.cpp
    cyclonedds/cyclonedds_topic_endpoint.cpp
    cyclonedds/cyclonedds_writer_listener.cpp
  PUBLIC_LIBS vtt::dds_transport
  PRIVATE_LIBS vtt::dds_cyclonedds_types CycloneDDS::ddsc)

vtt_add_library(dds
  SOURCES
    transport/endpoint_factory.cpp
    transport/participant.cpp
    transport/type_user_data.cpp  # endpoint USER_DATA typehash (ROS 2 Iron+), from vtt::ros2
  PUBLIC_LIBS vtt::dds_transport
  PRIVATE_LIBS vtt::dds_fastdds vtt::dds_cyclonedds vtt::ros2
    # serialize/deserialize (transport/cdr.hpp): the vendors' CDR, without their generated headers
    $<LINK_ONLY:vtt::dds_fastdds_types> $<LINK_ONLY:vtt::dds_cyclonedds_types>)
