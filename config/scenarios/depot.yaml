# Planning on Nav2's depot map (issue 16): the map gives workspace and obstacles (604 x 307 cells
# of 0.05 m, 1200 obstacle boxes), robot bounds as in reference.yaml. Start near the bottom-left
# corner heading east, goal near the top-right corner, about 30 m apart, around the shelves.
# Format: components/scenario/scenario_loader.hpp. Lengths m, angles rad, times s.
name: depot
map: ../maps/depot.yaml
initial: {x: [1.9, 2.1], y: [1.9, 2.1], theta: [-0.05, 0.05]}
goal: {x: [27, 28.5], y: [13.3, 14.5], theta: any}
controls: {v: [0.2, 1.0], u: [-1, 1]}
disturbance: {speed_relative: 0.02, turn_rate: 0.02}
sensor: {x: 0.02, y: 0.02, theta: 0.01}
tracking_margin: {x: 0.25, y: 0.25, theta: 0.15}
planner:
  seed: 1
  max_iterations: 100000
  max_time_s: .inf          # iteration-bounded: same seed, same tube
  edge_duration_s: 1.0
  steps_per_edge: 4
  goal_bias: 0.1
  heading_weight: 0.5
  max_edge_attempts: 3
  progress_every: 2000
  mode: tracking_margin
