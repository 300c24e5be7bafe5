armkit_robot: 1
name: spherical3
description: spherical (polar) RRP arm; d1 = 0.5 m, radial stroke d3 from 0.3 to 1.0 m
family: spherical3
convention: standard
units: {length: m, angle: deg}
gravity: [0.0, 0.0, -9.81]
links:
  - {joint: R, a: 0, alpha: -90, d: 0.5, theta: 0, qlim: [-180, 180], qd_max: 90, qdd_max: 180,
     mass: 10.0, com: [0, 0, 0], inertia: [[0.2, 0, 0], [0, 0.2, 0], [0, 0, 0.2]], radius: 0.1}
  - {joint: R, a: 0, alpha: 90, d: 0, theta: 0, qlim: [-120, 120], qd_max: 90, qdd_max: 180,
     mass: 5.0, com: [0, 0, 0], inertia: [[0.05, 0, 0], [0, 0.05, 0], [0, 0, 0.05]], radius: 0.08}
  - {joint: P, a: 0, alpha: 0, d: 0, theta: 0, qlim: [0.3, 1.0], qd_max: 0.5, qdd_max: 1.0,
     mass: 2.0, com: [0, 0, -0.3], inertia: [[0.06, 0, 0], [0, 0.06, 0], [0, 0, 0.002]], radius: 0.04}
poses:
  ready: [0, 45, 0.6]
  zero: [0, 0, 0.3]
