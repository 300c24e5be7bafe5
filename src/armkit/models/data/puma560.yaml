# Kinematic and dynamic parameters: B. Armstrong, O. Khatib, J. Burdick, 'The explicit
# dynamic model and inertial parameters of the PUMA 560 arm', ICRA 1986, as tabulated in
# P. Corke's Robotics Toolbox (roboticstoolbox-python 1.5.0, models.DH.Puma560, with the
# 0.67183 m pedestal as d1); values taken from tests/data/peer_models/puma560.json.
# Motor inertia Jm, gear ratio G, viscous B and Coulomb Tc friction are motor-side.
# qd_max / qdd_max are representative figures chosen for armkit (Unimation did not
# publish per-joint limits in these sources): deg/s and deg/s^2.
armkit_robot: 1
name: puma560
description: Unimation PUMA 560, 6R with spherical wrist (Armstrong, Khatib and Burdick 1986 dynamics)
family: puma
convention: standard
units: {length: m, angle: deg}
gravity: [0.0, 0.0, -9.81]
links:
  - {joint: R, a: 0.0, alpha: 90.0, d: 0.67183, theta: 0.0, qlim: [-160.0, 160.0], qd_max: 100, qdd_max: 300, inertia: [[0.0, 0.0, 0.0], [0.0, 0.35, 0.0], [0.0, 0.0, 0.0]], Jm: 0.0002, G: -62.6111, B: 0.00148, Tc: [0.395, -0.435], radius: 0.1}
  - {joint: R, a: 0.4318, alpha: 0.0, d: 0.0, theta: 0.0, qlim: [-45.0, 225.0], qd_max: 95, qdd_max: 250, mass: 17.4, com: [-0.3638, 0.006, 0.2275], inertia: [[0.13, 0.0, 0.0], [0.0, 0.524, 0.0], [0.0, 0.0, 0.539]], Jm: 0.0002, G: 107.815, B: 0.000817, Tc: [0.126, -0.071], radius: 0.08}
  - {joint: R, a: 0.0203, alpha: -90.0, d: 0.15005, theta: 0.0, qlim: [-225.0, 45.0], qd_max: 150, qdd_max: 400, mass: 4.8, com: [-0.0203, -0.0141, 0.07], inertia: [[0.066, 0.0, 0.0], [0.0, 0.086, 0.0], [0.0, 0.0, 0.0125]], Jm: 0.0002, G: -53.7063, B: 0.00138, Tc: [0.132, -0.105], radius: 0.06}
  - {joint: R, a: 0.0, alpha: 90.0, d: 0.4318, theta: 0.0, qlim: [-110.0, 170.0], qd_max: 190, qdd_max: 700, mass: 0.82, com: [0.0, 0.019, 0.0], inertia: [[0.0018, 0.0, 0.0], [0.0, 0.0013, 0.0], [0.0, 0.0, 0.0018]], Jm: 3.3e-05, G: 76.0364, B: 7.12e-05, Tc: [0.0112, -0.0169], radius: 0.05}
  - {joint: R, a: 0.0, alpha: -90.0, d: 0.0, theta: 0.0, qlim: [-100.0, 100.0], qd_max: 140, qdd_max: 700, mass: 0.34, inertia: [[0.0003, 0.0, 0.0], [0.0, 0.0004, 0.0], [0.0, 0.0, 0.0003]], Jm: 3.3e-05, G: 71.923, B: 8.26e-05, Tc: [0.00926, -0.0145], radius: 0.04}
  - {joint: R, a: 0.0, alpha: 0.0, d: 0.0, theta: 0.0, qlim: [-266.0, 266.0], qd_max: 230, qdd_max: 900, mass: 0.09, com: [0.0, 0.0, 0.032], inertia: [[0.00015, 0.0, 0.0], [0.0, 0.00015, 0.0], [0.0, 0.0, 4e-05]], Jm: 3.3e-05, G: 76.686, B: 3.67e-05, Tc: [0.00396, -0.0105], radius: 0.03}
poses:
  ready: [0.0, 90.0, -90.0, 0.0, 0.0, 0.0]
  zero: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  nominal: [0.0, 45.0, -180.0, 0.0, 45.0, 0.0]
  stretch: [0.0, 0.0, -90.0, 0.0, 0.0, 0.0]
