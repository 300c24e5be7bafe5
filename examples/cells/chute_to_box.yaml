# The classic chute-to-box cell: a part waits at the end of a chute (PART) and is dropped
# into a box (BOX). The program approaches PART from 50 mm above, moves straight down,
# closes at once, departs straight up 150 mm, moves in a straight line to 200 mm above the
# box, moves down, opens and departs 75 mm. The straight lines (part -> above the box
# included) were checked with IK along the way for the PUMA 560: reachable, one
# configuration, theta5 between -40 and -16 deg (away from the wrist singularity).
armkit_cell: 1
name: chute-to-box
robot: puma560
units: {length: mm, angle: deg}
locations:
  PART: [250, -600, 350, 0, 180, 0]       # grasp pose of the part at the chute's end
  BOX:  [600, 250, 350, 0, 180, 0]        # where the part is let go, inside the box
  "#SAFE": [0, 90, -90, 0, 0, 0]
inputs:
  12: {sensor: PART}                      # part-present sensor at the chute
gripper: {open_signal: 5, close_signal: 6, max_gap: 80, speed_s: 0.2, max_force: 100}
parts:
  - {name: widget, at: PART, size: [40, 40, 40], grasp_tolerance: 10}
floor_z: 0
wait_timeout: 60
