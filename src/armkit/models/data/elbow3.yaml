armkit_robot: 1
name: elbow3
description: articulated (elbow) RRR arm of Lecture 11 without shoulder offset; d1 = 0.5, a2 = a3 = 0.4 m
family: elbow3
convention: standard
units: {length: m, angle: deg}
gravity: [0.0, 0.0, -9.81]
links:
  - {joint: R, a: 0, alpha: 90, d: 0.5, theta: 0, qlim: [-180, 180], qd_max: 120, qdd_max: 300,
     mass: 8.0, com: [0, -0.25, 0], inertia: [[0.15, 0, 0], [0, 0.05, 0], [0, 0, 0.15]], radius: 0.08}
  - {joint: R, a: 0.4, alpha: 0, d: 0, theta: 0, qlim: [-180, 180], qd_max: 120, qdd_max: 300,
     mass: 6.0, com: [-0.2, 0, 0], inertia: [[0.01, 0, 0], [0, 0.08, 0], [0, 0, 0.08]], radius: 0.06}
  - {joint: R, a: 0.4, alpha: 0, d: 0, theta: 0, qlim: [-180, 180], qd_max: 150, qdd_max: 400,
     mass: 3.0, com: [-0.2, 0, 0], inertia: [[0.005, 0, 0], [0, 0.04, 0], [0, 0, 0.04]], radius: 0.05}
poses:
  ready: [0, 45, -90]
  zero: [0, 0, 0]
