# Parameters of the map server process (vtt_map_server --help lists them all). ROS 2 parameter
# file, with nav2_map_server's parameter names:
#   vtt_map_server --ros-args --params-file config/map_server.yaml
# Relative paths are relative to this file's folder.
/**/map_server:
  ros__parameters:
    yaml_filename: maps/depot.yaml
    topic_name: map
    frame_id: map
    qos_file: qos/vtt.yaml
