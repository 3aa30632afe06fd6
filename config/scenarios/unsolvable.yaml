# The goal corner is walled off: the planner proves it at once (status unsolvable: the goal is not
# connected to the start, by a paving of the free space) and exits 1, never with a tube.
name: unsolvable
workspace: {x: [0, 10], y: [0, 10]}
obstacles:
  - {x: [2.5, 3.5], y: [0, 6]}
  - {x: [5.5, 6.5], y: [4, 10]}
  - {x: [6.5, 10], y: [3, 4]}
  - {x: [3.5, 5.5], y: [0, 4]}
initial: {x: [0.9, 1.1], y: [0.9, 1.1], theta: [1.5207963267948965, 1.6207963267948966]}
goal: {x: [8, 9.5], y: [0.5, 2.5], theta: any}
controls: {v: [0.2, 1.0], u: [-1, 1]}
disturbance: {speed_relative: 0.02, turn_rate: 0.02}
sensor: {x: 0.02, y: 0.02, theta: 0.01}
tracking_margin: {x: 0.25, y: 0.25, theta: 0.15}
planner:
  seed: 1
  max_iterations: 5000
  max_time_s: 10
