armkit_robot: 1
name: planar2
description: two-link planar arm (a1 = a2 = 1 m) in the vertical x-y plane, gravity along -y
family: planar2
convention: standard
units: {length: m, angle: deg}
gravity: [0.0, -9.81, 0.0]
# Uniform 1 kg rods of length 1 m: centre of mass half-way back along x_i of the link frame,
# inertia about it m L^2 / 12 about y_i and z_i.
links:
  - {joint: R, a: 1.0, alpha: 0, d: 0, theta: 0, qlim: [-180, 180], qd_max: 180, qdd_max: 360,
     mass: 1.0, com: [-0.5, 0, 0], inertia: [[0, 0, 0], [0, 0.0833333333333333, 0], [0, 0, 0.0833333333333333]],
     radius: 0.04}
  - {joint: R, a: 1.0, alpha: 0, d: 0, theta: 0, qlim: [-170, 170], qd_max: 180, qdd_max: 360,
     mass: 1.0, com: [-0.5, 0, 0], inertia: [[0, 0, 0], [0, 0.0833333333333333, 0], [0, 0, 0.0833333333333333]],
     radius: 0.04}
poses:
  ready: [0, 90]
  zero: [0, 0]
