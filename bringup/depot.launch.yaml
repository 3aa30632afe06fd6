# The demo on a map nobody here drew: Nav2's depot (config/maps/depot.yaml), served on /map by
# vtt_map_server as nav2_map_server would. The planner takes its obstacles from /map (occupied and
# unknown cells) and plans the scenario's start and goal once the map has arrived; the tracker
# and the plant check every tube and command against the same map, read from the file the
# scenario names (config/scenarios/depot.yaml: map: ../maps/depot.yaml).
#   vtt_launch bringup/depot.launch.yaml [seed:=N] [planner_dds:=V] [tracker_dds:=V] [plant_dds:=V]
#   vtt_demo --launch bringup/depot.launch.yaml      (progress, summary and Figure 6)
# As in demo.launch.yaml, the plant decides when the run is over (goal reached: exit 0).
launch:
  - arg: {name: scenario, default: $(find-pkg-share vtt)/config/scenarios/depot.yaml, description: "scenario of planner, tracker and plant"}
  - arg: {name: map, default: $(find-pkg-share vtt)/config/maps/depot.yaml, description: "the map vtt_map_server serves"}
  - arg: {name: seed, default: "1", description: "the plant's disturbance, sensor offsets and true start"}
  - arg: {name: map_server_dds, default: cyclonedds, description: "fastdds or cyclonedds"}
  - arg: {name: planner_dds, default: fastdds, description: "fastdds or cyclonedds"}
  - arg: {name: tracker_dds, default: cyclonedds, description: "fastdds or cyclonedds"}
  - arg: {name: plant_dds, default: fastdds, description: "fastdds or cyclonedds"}
  - let: {name: cfg, value: $(find-pkg-share vtt)/config}
  - node:
      exec: vtt_map_server
      name: map_server
      param: [{from: $(var cfg)/map_server.yaml}, {name: yaml_filename, value: $(var map)}]
      on_exit: shutdown
      dds: $(var map_server_dds)
  - node:
      exec: vtt_planner
      name: planner
      args: "--scenario $(var scenario)"
      param: [{from: $(var cfg)/planner.yaml}, {name: map_source, value: topic}]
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
