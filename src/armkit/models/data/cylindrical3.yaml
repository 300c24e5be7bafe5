armkit_robot: 1
name: cylindrical3
description: three-link cylindrical arm of Table 11.4 (theta1*, d2*, d3*), d1 = 0.5 m
family: cylindrical3
convention: standard
units: {length: m, angle: deg}
gravity: [0.0, 0.0, -9.81]
# Table 11.4: link 1 (a 0, alpha 0, d1, theta1*), link 2 (0, -90, d2*, 0), link 3 (0, 0, d3*, 0).
links:
  - {joint: R, a: 0, alpha: 0, d: 0.5, theta: 0, qlim: [-180, 180], qd_max: 90, qdd_max: 180,
     mass: 10.0, com: [0, 0, -0.25], inertia: [[0.3, 0, 0], [0, 0.3, 0], [0, 0, 0.1]], radius: 0.1}
  - {joint: P, a: 0, alpha: -90, d: 0, theta: 0, qlim: [0.0, 1.0], qd_max: 0.5, qdd_max: 1.0,
     mass: 5.0, com: [0, 0, 0], inertia: [[0.05, 0, 0], [0, 0.05, 0], [0, 0, 0.05]], radius: 0.08}
  - {joint: P, a: 0, alpha: 0, d: 0, theta: 0, qlim: [0.2, 0.8], qd_max: 0.5, qdd_max: 1.0,
     mass: 2.0, com: [0, 0, -0.2], inertia: [[0.03, 0, 0], [0, 0.03, 0], [0, 0, 0.002]], radius: 0.04}
poses:
  ready: [0, 0.5, 0.5]
  zero: [0, 0.0, 0.2]
