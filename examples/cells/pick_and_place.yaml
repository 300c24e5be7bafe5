# The notes' pick-and-place cell (Lecture 7, "Program for PNP activity").
# A part slides down a chute; a sensor on input 12 says it has arrived at PICK-UP. The gripper
# is driven by outputs: SIGNAL 5 opens it, SIGNAL 6 closes it. The program carries the part to
# the pallet: PALLET is the point 50 mm above where the part is set down (the notes' PLACE
# branch lowers the part with MOVE Z(-50), opens, and rises with MOVE Z(50)); that spot is
# named DROP so the result can say where the part ended. All locations were checked with IK
# for the PUMA 560, tool pointing down (o, a, t = 0, 180, 0), with the wrist well away from
# its singularity (|theta5| > 30 deg).
armkit_cell: 1
name: pick-and-place
robot: puma560
units: {length: mm, angle: deg}
locations:
  INTER:   [250, -600, 500, 0, 180, 0]    # 150 mm above the chute
  PICK-UP: [250, -600, 350, 0, 180, 0]    # where the part is gripped at the chute
  PALLET:  [650, 100, 450, 0, 180, 0]     # 50 mm above the place on the pallet
  DROP:    [650, 100, 400, 0, 180, 0]     # where the part is set down
  "#SAFE": [0, 90, -90, 0, 0, 0]          # precision point (joint angles): the ready pose
inputs:
  12: {sensor: PICK-UP}                   # on while a part rests at the chute's end
gripper: {open_signal: 5, close_signal: 6, max_gap: 80, speed_s: 0.2, max_force: 100}
parts:
  - {name: widget, at: PICK-UP, size: [40, 40, 40], grasp_tolerance: 10, arrive: {at: 2.0}}
floor_z: 0
wait_timeout: 60
