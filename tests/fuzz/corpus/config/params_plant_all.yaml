/**:
  ros__parameters:
    use_sim_time: false
/plant:
  ros__parameters:
    scenario_file: scenarios/reference.yaml
    qos_file: qos/vtt.yaml
    seed: 7
    initial_state: [1.0, 1.0, 1.57]
    pose_period_s: 0.02
    command_deadline_s: 0.08
    disturbance_mode: bang_bang
    containment: position
    tube_check_behind_boxes: 8
    tube_check_ahead_boxes: 24
robot1:
  tracker:
    ros__parameters:
      scenario_file: /abs/scenario.yaml
      qos_file: qos.yaml
      shorter_horizons_s: [0.06]
      taylor_order: 4
