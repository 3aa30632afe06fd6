# The reference scenario of issue 4 (the paper's Figure 5 setting). Format:
# components/scenario/scenario_loader.hpp. Lengths m, angles rad, times s.
name: reference
workspace: {x: [0, 10], y: [0, 10]}
obstacles:
  - {x: [2.5, 3.5], y: [0, 6]}
  - {x: [5.5, 6.5], y: [4, 10]}
# theta: pi/2 -+ 0.05 (the doubles nearest to the double computations pi/2 - 0.05, pi/2 + 0.05)
initial: {x: [0.9, 1.1], y: [0.9, 1.1], theta: [1.5207963267948965, 1.6207963267948966]}
goal: {x: [8, 9.5], y: [0.5, 2.5], theta: any}
controls: {v: [0.2, 1.0], u: [-1, 1]}
# applied v = v_cmd (1 + d), |d| <= 0.02; applied u = u_cmd + e, |e| <= 0.02 rad/s
disturbance: {speed_relative: 0.02, turn_rate: 0.02}
# half-widths of the plant's pose enclosure
sensor: {x: 0.02, y: 0.02, theta: 0.01}
# the tracker holds the robot within these half-widths of the nominal state at each tree node
tracking_margin: {x: 0.25, y: 0.25, theta: 0.15}
planner:
  seed: 1
  max_iterations: 20000
  max_time_s: .inf          # iteration-bounded: same seed, same tube
  edge_duration_s: 1.0
  steps_per_edge: 4         # 0.25 s steps: one tube box each
  goal_bias: 0.1
  heading_weight: 0.5
  max_edge_attempts: 3
  progress_every: 500
  mode: tracking_margin
# Every decimal above means its exact value: the loader reads each bound as the closest double on
# its safe side (obstacles and the start box grow; workspace, goal and controls shrink;
# disturbance, sensor and margins grow), so 0.9 covers the real 0.9 and the start headings hold
# both 17-digit decimals written. Exact decimals (2.5, 0.5) stay exact.
