# Kinematic and dynamic parameters as tabulated in P. Corke's Robotics Toolbox
# (roboticstoolbox-python 1.5.0, models.DH.Stanford); from tests/data/peer_models/stanford.json.
# qd_max / qdd_max are representative figures chosen for armkit (deg/s, m/s for joint 3).
armkit_robot: 1
name: stanford
description: Stanford arm (Scheinman), RRPRRR with spherical wrist
family: stanford
convention: standard
units: {length: m, angle: deg}
gravity: [0.0, 0.0, -9.81]
links:
  - {joint: R, a: 0.0, alpha: -90.0, d: 0.412, theta: 0.0, qlim: [-170.0, 170.0], qd_max: 90, qdd_max: 180, mass: 9.29, com: [0.0, 0.0175, -0.1105], inertia: [[0.276, 0.0, 0.0], [0.0, 0.255, 0.0], [0.0, 0.0, 0.071]], Jm: 0.953, radius: 0.1}
  - {joint: R, a: 0.0, alpha: 90.0, d: 0.154, theta: 0.0, qlim: [-170.0, 170.0], qd_max: 90, qdd_max: 180, mass: 5.01, com: [0.0, -1.054, 0.0], inertia: [[0.108, 0.0, 0.0], [0.0, 0.018, 0.0], [0.0, 0.0, 0.1]], Jm: 2.193, radius: 0.08}
  - {joint: P, a: 0.0203, alpha: 0.0, d: 0.0, theta: -90.0, qlim: [0.3048, 1.27], qd_max: 0.5, qdd_max: 1.0, mass: 4.25, com: [0.0, 0.0, -6.447], inertia: [[2.51, 0.0, 0.0], [0.0, 2.51, 0.0], [0.0, 0.0, 0.006]], Jm: 0.782, radius: 0.05}
  - {joint: R, a: 0.0, alpha: -90.0, d: 0.0, theta: 0.0, qlim: [-170.0, 170.0], qd_max: 180, qdd_max: 360, mass: 1.08, com: [0.0, 0.092, -0.054], inertia: [[0.002, 0.0, 0.0], [0.0, 0.001, 0.0], [0.0, 0.0, 0.001]], Jm: 0.106, radius: 0.04}
  - {joint: R, a: 0.0, alpha: 90.0, d: 0.0, theta: 0.0, qlim: [-90.0, 90.0], qd_max: 180, qdd_max: 360, mass: 0.63, com: [0.0, 0.566, 0.003], inertia: [[0.003, 0.0, 0.0], [0.0, 0.0004, 0.0], [0.0, 0.0, 0.0]], Jm: 0.097, radius: 0.04}
  - {joint: R, a: 0.0, alpha: 0.0, d: 0.0, theta: 0.0, qlim: [-170.0, 170.0], qd_max: 180, qdd_max: 360, mass: 0.51, com: [0.0, 0.0, 1.554], inertia: [[0.013, 0.0, 0.0], [0.0, 0.013, 0.0], [0.0, 0.0, 0.0003]], Jm: 0.02, radius: 0.03}
poses:
  ready: [0.0, 0.0, 0.6, 0.0, 0.0, 0.0]
  zero: [0.0, 0.0, 0.3048, 0.0, 0.0, 0.0]
