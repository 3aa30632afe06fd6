# Parameters of the plant process (vtt_plant --help lists them all). ROS 2 parameter file:
#   vtt_plant --ros-args --params-file config/timing.yaml --params-file config/plant.yaml
# Relative paths are relative to this file's folder.
/**/plant:  # every node named plant, in any namespace (-r __ns:=/robot1 -> /robot1/plant)
  ros__parameters:
    scenario_file: scenarios/reference.yaml  # bounds, disturbance, sensor, start and goal
    qos_file: qos/vtt.yaml
    frame_id: map
    seed: 1                        # disturbance, sensor offsets, the true start in the initial box
    ground_truth_period_s: 0.01    # debug topic for tests and Figure 6
    status_period_s: 0.2
    # Timing shared with the tracker (pose_period_s, command_deadline_s): config/timing.yaml.
    max_command_horizon_s: 0.5
    max_command_lead_s: 0.5
    # The worst case by default: the actuation disturbance is always at the bounds, held for a
    # random time in (0, 2 x disturbance_switch_period_s], at the corner that pushes the car away
    # from the centre of its tube box (a random corner before the tube is known). Also: none,
    # uniform (zero mean, never at the bounds), bang_bang (random corners every period).
    disturbance_switch_period_s: 0.005
    disturbance_mode: worst_case
    # What the simulated car applies, separate from what the proof assumes: the scenario's
    # declared bounds times this. 1 applies exactly the declared bounds; above 1 (1.5, 5, 25 in
    # the negative tests) simulates beyond them: warned at start, the tracker's model-violation
    # monitor must notice. The plant's own re-check of commands always uses the declared bounds.
    applied_disturbance_scale: 1.0
    # Where the truth lies in the pose enclosure: corner (exactly on a random corner, the worst
    # case for the proof) or uniform (offset uniformly inside the sensor bounds).
    sensor_mode: corner
    max_run_time_s: 120.0          # or twice a longer tube's duration after it arrived
    linger_s: 0.5
    # Defence in depth: the plant checks every command against the tube itself (the claimed
    # enclosure, and its own validated simulation from its own pose) and refuses one that fails.
    # containment must be the tracker's; the window is in tube boxes around the robot's own box.
    containment: pose
    tube_check_behind_boxes: 8
    tube_check_ahead_boxes: 24
