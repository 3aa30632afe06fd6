# Two robots on one DDS domain, each the main demo (demo.launch.yaml) in a namespace of its own:
# /robot1/vtt/tube, /robot1/vtt/pose, ... and /robot2/vtt/..., one shared /diagnostics. The
# config files' /**/planner, /**/tracker and /**/plant blocks reach the namespaced nodes.
#   vtt_launch bringup/two_robots.launch.yaml [seed1:=N] [seed2:=N] [scenario:=FILE]
#   vtt_ros node list      ->  /robot1/planner /robot1/plant ... /robot2/tracker
# Each robot is one include; robot2 swaps the vendors of robot1, so both cross vendors.
# The plants keep demo.launch.yaml's on_exit: shutdown: the first robot to reach its goal ends
# the launch, and the other robot's nodes are stopped with SIGINT.
launch:
  - arg: {name: scenario, default: $(find-pkg-share vtt)/config/scenarios/reference.yaml, description: "scenario file of both robots"}
  - arg: {name: seed1, default: "1", description: "robot1's disturbance, sensor offsets and true start"}
  - arg: {name: seed2, default: "2", description: "robot2's disturbance, sensor offsets and true start"}
  - group:
      - push-ros-namespace: {namespace: robot1}
      - include:
          file: $(dirname)/demo.launch.yaml
          arg:
            - {name: scenario, value: $(var scenario)}
            - {name: seed, value: $(var seed1)}
  - group:
      - push-ros-namespace: {namespace: robot2}
      - include:
          file: $(dirname)/demo.launch.yaml
          arg:
            - {name: scenario, value: $(var scenario)}
            - {name: seed, value: $(var seed2)}
            - {name: planner_dds, value: cyclonedds}
            - {name: tracker_dds, value: fastdds}
            - {name: plant_dds, value: cyclonedds}
