# The initial box overlaps the first obstacle: status start_in_collision.
name: start_in_collision
workspace: {x: [0, 10], y: [0, 10]}
obstacles:
  - {x: [2.5, 3.5], y: [0, 6]}
  - {x: [5.5, 6.5], y: [4, 10]}
initial: {x: [2.4, 2.6], y: [0.9, 1.1], theta: [1.5207963267948965, 1.6207963267948966]}
goal: {x: [8, 9.5], y: [0.5, 2.5], theta: any}
controls: {v: [0.2, 1.0], u: [-1, 1]}
disturbance: {speed_relative: 0.02, turn_rate: 0.02}
sensor: {x: 0.02, y: 0.02, theta: 0.01}
tracking_margin: {x: 0.25, y: 0.25, theta: 0.15}
