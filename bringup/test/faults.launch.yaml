# The main demo with the knobs the fault tests (tests/integration/faults/) need: each node's
# vendor, respawn of the tracker and of the planner, and the plant optional (a test that kills
# the plant starts it itself, so that its death does not end the launch).
#   vtt_launch bringup/test/faults.launch.yaml respawn_tracker:=true tracker_dds:=fastdds
# Defaults: the mixed arrangement of bringup/demo.launch.yaml, nothing respawned. The plant
# decides when the run is over (goal reached: exit 0) and on_exit: shutdown stops the others
# with SIGINT; with plant:=false every node runs until the launcher is signalled.
launch:
  - arg: {name: scenario, default: $(find-pkg-share vtt)/config/scenarios/reference.yaml, description: "scenario file of all three nodes"}
  - arg: {name: seed, default: "1", description: "the plant's disturbance, sensor offsets and true start"}
  - arg: {name: planner_dds, default: fastdds, description: "fastdds or cyclonedds"}
  - arg: {name: tracker_dds, default: cyclonedds, description: "fastdds or cyclonedds"}
  - arg: {name: plant_dds, default: fastdds, description: "fastdds or cyclonedds"}
  - arg: {name: respawn_tracker, default: "false", description: "restart the tracker when it dies"}
  - arg: {name: respawn_planner, default: "false", description: "restart the planner when it dies"}
  - arg: {name: respawn_delay, default: "1.0", description: "seconds between a death and the restart"}
  - arg: {name: plant, default: "true", description: "start the plant (false: the test starts it)"}
  - let: {name: cfg, value: $(find-pkg-share vtt)/config}
  - node:
      exec: vtt_planner
      name: planner
      args: "--scenario $(var scenario)"
      param: [{from: $(var cfg)/planner.yaml}]
      respawn: $(var respawn_planner)
      respawn_delay: $(var respawn_delay)
      dds: $(var planner_dds)
  - node:
      exec: vtt_tracker
      name: tracker
      args: "--scenario $(var scenario)"
      param: [{from: $(var cfg)/timing.yaml}, {from: $(var cfg)/tracker.yaml}]
      respawn: $(var respawn_tracker)
      respawn_delay: $(var respawn_delay)
      dds: $(var tracker_dds)
  - node:
      exec: vtt_plant
      name: plant
      args: "--scenario $(var scenario)"
      param: [{from: $(var cfg)/timing.yaml}, {from: $(var cfg)/plant.yaml}, {name: seed, value: $(var seed)}]
      if: $(var plant)
      on_exit: shutdown
      dds: $(var plant_dds)
