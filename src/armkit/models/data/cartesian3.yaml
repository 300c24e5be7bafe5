armkit_robot: 1
name: cartesian3
description: Cartesian (gantry-style) PPP arm; d1 moves along z0, d2 along y0, d3 along x0
family: cartesian3
convention: standard
units: {length: m, angle: deg}
gravity: [0.0, 0.0, -9.81]
links:
  - {joint: P, a: 0, alpha: -90, d: 0, theta: 0, qlim: [0.0, 1.0], qd_max: 1.0, qdd_max: 2.0,
     mass: 8.0, radius: 0.06}
  - {joint: P, a: 0, alpha: -90, d: 0, theta: -90, qlim: [0.0, 1.0], qd_max: 1.0, qdd_max: 2.0,
     mass: 5.0, radius: 0.05}
  - {joint: P, a: 0, alpha: 0, d: 0, theta: 0, qlim: [0.0, 1.0], qd_max: 1.0, qdd_max: 2.0,
     mass: 2.0, radius: 0.04}
poses:
  ready: [0.5, 0.5, 0.5]
  zero: [0, 0, 0]
