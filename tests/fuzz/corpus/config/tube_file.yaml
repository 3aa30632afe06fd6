format: vtt_tube
version: 1
scenario: "reference"
plan_id: 3
workspace: {x: [0, 10], y: [0, 10]}
obstacles:
  - {x: [2.5, 3.5], y: [0, 6]}
initial: {x: [0.9, 1.1], y: [0.9, 1.1], theta: [1.52, 1.62]}
goal: {x: [8, 9.5], y: [0.5, 2.5], theta: any}
boxes:
  - {t: [0, 0.25], x: [0.8, 1.2], y: [0.8, 1.4], theta: [1.5, 1.7], dz1: [-0.1, 0.1], dz2: [0.9, 1]}
  - {t: [0.25, 0.5], x: [0.8, 1.2], y: [1.1, 1.6], theta: [1.5, 1.7], dz1: [-0.1, 0.1], dz2: [0.9, 1]}
  - {t: [0.5, 0.75], x: [0.8, 1.2], y: [1.4, 1.9], theta: [1.5, 1.7], dz1: [-0.1, 0.1], dz2: [0.9, 1]}
edges:
  - {v: 1, u: 0, t_start: 0, step: 0.25, first_box: 0, box_count: 2, chained: true,
     nominal: [1, 1, 1.5707963267948966], start: {x: [0.9, 1.1], y: [0.9, 1.1], theta: [1.52, 1.62]}}
