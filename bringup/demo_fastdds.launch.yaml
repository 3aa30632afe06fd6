# The main demo with every node on Fast DDS.
#   vtt_launch bringup/demo_fastdds.launch.yaml
# The plant decides when the run is over (goal reached: exit 0); on_exit: shutdown then stops the
# others with SIGINT, and the launcher's exit status is the plant's (bringup/README.md). Planner
# and tracker run until then: either one exiting means it failed (no tube, a bad parameter), and
# on_exit: shutdown ends the run at once with its status instead of leaving the plant waiting.
# tools/demo runs this through vtt_demo, which also checks the run and draws Figure 6.
launch:
  - arg: {name: scenario, default: $(find-pkg-share vtt)/config/scenarios/reference.yaml, description: "scenario file of all three nodes"}
  - arg: {name: seed, default: "1", description: "the plant's disturbance, sensor offsets and true start"}
  - let: {name: cfg, value: $(find-pkg-share vtt)/config}
  - node:
      exec: vtt_planner
      name: planner
      args: "--scenario $(var scenario)"
      param: [{from: $(var cfg)/planner.yaml}]
      on_exit: shutdown
      dds: fastdds
  - node:
      exec: vtt_tracker
      name: tracker
      args: "--scenario $(var scenario)"
      param: [{from: $(var cfg)/timing.yaml}, {from: $(var cfg)/tracker.yaml}]
      on_exit: shutdown
      dds: fastdds
  - node:
      exec: vtt_plant
      name: plant
      args: "--scenario $(var scenario)"
      param: [{from: $(var cfg)/timing.yaml}, {from: $(var cfg)/plant.yaml}, {name: seed, value: $(var seed)}]
      on_exit: shutdown
      dds: fastdds
