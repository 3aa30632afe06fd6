# A wall across the workspace with one 1.4 m gap: the tube boxes (about 0.6-0.8 m wide) must
# thread it. Solvable, but needs more iterations than the reference.
name: narrow_passage
workspace: {x: [0, 10], y: [0, 10]}
obstacles:
  - {x: [4.5, 5.5], y: [0, 4.3]}
  - {x: [4.5, 5.5], y: [5.7, 10]}
initial: {x: [0.9, 1.1], y: [4.9, 5.1], theta: [-0.05, 0.05]}
goal: {x: [8, 9.5], y: [4, 6], theta: any}
controls: {v: [0.2, 1.0], u: [-1, 1]}
disturbance: {speed_relative: 0.02, turn_rate: 0.02}
sensor: {x: 0.02, y: 0.02, theta: 0.01}
tracking_margin: {x: 0.25, y: 0.25, theta: 0.15}
planner:
  seed: 1
  max_iterations: 40000
  max_time_s: .inf
  edge_duration_s: 1.0
  steps_per_edge: 4
