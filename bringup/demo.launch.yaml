# The main demo: planner, tracker and plant as three processes on the reference scenario,
# each on the DDS implementation its argument names (default: mixed vendors, so the tube, the
# poses and the commands all cross from one vendor to the other).
#   vtt_launch bringup/demo.launch.yaml [planner_dds:=V] [tracker_dds:=V] [plant_dds:=V]   (V: fastdds, cyclonedds)
# The plant decides when the run is over (goal reached: exit 0); on_exit: shutdown then stops the
# others with SIGINT, and the launcher's exit status is the plant's (bringup/README.md). Planner
# and tracker run until then: either one exiting means it failed (no tube, a bad parameter), and
# on_exit: shutdown ends the run at once with its status instead of leaving the plant waiting.
# tools/demo runs this through vtt_demo, which also checks the run and draws Figure 6.
launch:
  - arg: {name: scenario, default: $(find-pkg-share vtt)/config/scenarios/reference.yaml, description: "scenario file of all three nodes"}
  - arg: {name: seed, default: "1", description: "the plant's disturbance, sensor offsets and true start"}
  - arg: {name: planner_dds, default: fastdds, description: "fastdds or cyclonedds"}
  - arg: {name: tracker_dds, default: cyclonedds, description: "fastdds or cyclonedds"}
  - arg: {name: plant_dds, default: fastdds, description: "fastdds or cyclonedds"}
  - let: {name: cfg, value: $(find-pkg-share vtt)/config}
  - node:
      exec: vtt_planner
      name: planner
      args: "--scenario $(var scenario)"
      param: [{from: $(var cfg)/planner.yaml}]
      on_exit: shutdown
      dds: $(var planner_dds)
  - node:
      exec: vtt_tracker
      name: tracker
      args: "--scenario $(var scenario)"
      param: [{from: $(var cfg)/timing.yaml}, {from: $(var cfg)/tracker.yaml}]
      on_exit: shutdown
      dds: $(var tracker_dds)
  - node:
      exec: vtt_plant
      name: plant
      args: "--scenario $(var scenario)"
      param: [{from: $(var cfg)/timing.yaml}, {from: $(var cfg)/plant.yaml}, {name: seed, value: $(var seed)}]
      on_exit: shutdown
      dds: $(var plant_dds)
