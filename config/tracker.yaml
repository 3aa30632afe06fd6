# Parameters of the tracker process (vtt_tracker --help lists them all). ROS 2 parameter file:
#   vtt_tracker --ros-args --params-file config/timing.yaml --params-file config/tracker.yaml
# Relative paths are relative to this file's folder. The values are those of the closed-loop
# test (tests/unit/core/tracking) and of the benchmark (BENCHMARKS.md, vtt_bench_tracker).
/**/tracker:  # every node named tracker, in any namespace (-r __ns:=/robot1 -> /robot1/tracker)
  ros__parameters:
    scenario_file: scenarios/reference.yaml  # control and disturbance bounds
    qos_file: qos/vtt.yaml                   # profiles "tube", "pose", "command", "markers", "status"
    frame_id: map
    # Requested deadline on /vtt/pose: twice the pose period (config/timing.yaml). Equal to the
    # period it was missed all the time (Fast DDS reports ~0.9 ms early; a pose 1 ms late is
    # normal on a loaded machine). Not shorter than the plant's pose period, else the QoS cannot
    # match.
    pose_deadline_s: 0.04
    pose_timeout_s: 0.1        # no pose for this long: stop commanding (the plant brakes)
    min_lead_s: 0.002          # never start a command earlier than now + this
    status_period_s: 0.2
    max_run_time_s: 0.0        # 0: until SIGINT/SIGTERM
    # Timing shared with the plant (control_period_s, pose_period_s): config/timing.yaml.
    # A command is valid for horizon_s, then the plant brakes, so a command validated up to its
    # horizon end keeps the robot in the tube forever.
    horizon_s: 0.1
    shorter_horizons_s: [0.06, 0.04]   # fallback level 1
    stop_horizon_s: 0.04               # fallback level 3: the validated stop
    # Endogenous dynamic feedback: s^2 + k1 s + k0 must be Hurwitz (k0 > 0, k1 > 0).
    k0: 4.0
    k1: 4.0
    # Reference (Hermite spline to a tube box midpoint).
    lookahead_distance_m: 0.3
    max_lookahead_boxes: 12
    max_reference_speed: 0.6   # m/s; slower than the planner's 1 m/s keeps turning authority
    replan_distance_m: 0.06
    # Validated check of every command: fixed steps, Taylor order, Taylor-model order.
    integration_step_s: 0.02
    taylor_order: 5
    tm_order: 2
    containment: pose          # pose: (x, y, theta) in the tube; position: (x, y) only
    # After a (re)start the plant may still run an earlier tracker's command, unknown to this one:
    # for this long after the first pose, any command the plant accepts is assumed possible in
    # the prefix and the monitor. At least the plant's max_command_lead_s + max_command_horizon_s.
    restart_unknown_command_s: 1.0
