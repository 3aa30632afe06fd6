# QoS profiles of the vtt topics (loaded by vtt::dds::load_qos_profiles).
# Keys: base, reliability (reliable|best_effort), durability (volatile|transient_local),
# history (keep_last|keep_all), depth, deadline, lifespan, lease ("<n> ns|us|ms|s" or infinite),
# liveliness (automatic|manual_by_topic). Unset durations are infinite.
# Compatibility rules (ros2-interop.md): a reader must not ask for more than the writer offers
# (reliable vs best effort, transient local vs volatile, a shorter deadline or lease).
profiles:
  # ROS 2's own profiles.
  default: {reliability: reliable, durability: volatile, history: keep_last, depth: 10}
  sensor_data: {reliability: best_effort, durability: volatile, history: keep_last, depth: 5}

  # The planner's tube: late joiners (a restarted tracker) must get the current plan.
  tube: {base: default, durability: transient_local, depth: 1}

  # The plant's pose enclosure and the tracker's commands: only the newest sample matters, and
  # silence is a fault. Best effort: a lost or late sample costs one control period by
  # construction, never a wait for a repair (a reliable reader delivers in order; with depth 1
  # both vendors happen to piggyback a heartbeat on every sample, which also limits a loss to
  # one period, but that is their choice, not a contract), and no acknowledgement per sample.
  # A lost one is covered already: the deadline (nodes set it to their control period; these
  # are defaults) reports the silence, the plant applies a command only within its horizon and
  # in sequence, and the tracker answers the newest pose. The lease lets a reader notice a dead
  # peer within half a second. A reader asking for reliable would not match (ros2-interop.md);
  # ros2 topic echo and rosbag2 adapt their request to the offer.
  pose: {base: default, reliability: best_effort, depth: 1, deadline: 100 ms,
         liveliness: automatic, lease: 500 ms}
  command: {base: default, reliability: best_effort, depth: 1, deadline: 100 ms,
            liveliness: automatic, lease: 500 ms}

  # What rviz shows: reliable (ros2-interop.md); transient local so a late rviz sees the scene.
  markers: {base: default, durability: transient_local, depth: 1}

  # /goal_pose as rviz's 2D Goal Pose tool publishes it (ROS 2's default QoS), and /map as
  # nav2_map_server does (reliable, transient local: a late subscriber still gets the map).
  goal: {base: default}
  map: {base: default, durability: transient_local, depth: 1}

  # diagnostic_msgs/DiagnosticArray status reports.
  status: {base: default, depth: 10}

  # ros_discovery_info, as rmw_dds_common publishes it.
  discovery_info: {base: default, durability: transient_local, depth: 1}
