# Parameters of the planner process (vtt_planner --help lists them all). ROS 2 parameter file:
#   vtt_planner --ros-args --params-file config/planner.yaml
# Relative paths are relative to this file's folder.
/**/planner:  # every node named planner, in any namespace (-r __ns:=/robot1 -> /robot1/planner)
  ros__parameters:
    scenario_file: scenarios/reference.yaml  # map, start, goal, bounds and the planner's tuning
    qos_file: qos/vtt.yaml                   # profiles "tube", "markers", "status"
    frame_id: map
    # Wall-clock budget on top of the scenario's iteration budget: a bounded wait for the other
    # processes. The iteration budget alone decides when it does not bite (same seed, same tube).
    max_time_s: 10.0
    status_period_s: 1.0
    exit_after_s: 0.0    # stay alive until SIGINT/SIGTERM: the tube is transient local
