armkit_robot: 1
name: scara
description: SCARA RRPR arm; a1 = 0.4 m, a2 = 0.3 m, column height 0.5 m, quill stroke 0.3 m down
family: scara
convention: standard
units: {length: m, angle: deg}
gravity: [0.0, 0.0, -9.81]
links:
  - {joint: R, a: 0.4, alpha: 0, d: 0.5, theta: 0, qlim: [-150, 150], qd_max: 300, qdd_max: 1200,
     mass: 6.0, com: [-0.2, 0, 0], inertia: [[0.01, 0, 0], [0, 0.09, 0], [0, 0, 0.09]], radius: 0.06}
  - {joint: R, a: 0.3, alpha: 180, d: 0, theta: 0, qlim: [-145, 145], qd_max: 400, qdd_max: 1500,
     mass: 4.0, com: [-0.15, 0, 0], inertia: [[0.005, 0, 0], [0, 0.035, 0], [0, 0, 0.035]], radius: 0.05}
  - {joint: P, a: 0, alpha: 0, d: 0, theta: 0, qlim: [0.0, 0.3], qd_max: 1.0, qdd_max: 5.0,
     mass: 1.0, com: [0, 0, -0.15], inertia: [[0.008, 0, 0], [0, 0.008, 0], [0, 0, 0.0005]], radius: 0.02}
  - {joint: R, a: 0, alpha: 0, d: 0.0, theta: 0, qlim: [-360, 360], qd_max: 1000, qdd_max: 3000,
     mass: 0.3, com: [0, 0, 0], inertia: [[0.0002, 0, 0], [0, 0.0002, 0], [0, 0, 0.0002]], radius: 0.02}
poses:
  ready: [0, 60, 0.1, 0]
  zero: [0, 0, 0, 0]
