# The peg-in-hole cell for examples/aml/peg_in_hole.aml (the classic AML program).
#
# A peg (20 mm across, 60 mm long) stands on a table block; a second block has a round
# hole (22 mm across, 40 mm deep) in its top face. The program was taught a little high
# above the peg (z 320 instead of 280 for the tool point), so its first grasp closes on
# nothing and the retry, 20 mm lower, finds the peg. The force section is the contact
# model of the simulated sensors (docs/aml.md): the peg pressing on a top face pushes
# back at 10 N/mm, the fingers squeezing the peg at 4 N/mm. Checked for the PUMA 560:
# every pose is reachable with the tool pointing down, theta5 between -37 and -23 deg.
armkit_cell: 1
name: peg-in-hole
robot: puma560
units: {length: mm, angle: deg}
locations:
  PEG:     [600, 150, 280, 0, 180, 0]     # where the peg stands (its centre)
  HOLE:    [600, -150, 250, 0, 180, 0]    # the hole's mouth
  IN-HOLE: [600, -150, 240, 0, 180, 0]    # the peg's centre when it sits in the hole
gripper: {open_signal: 5, close_signal: 6, max_gap: 50, speed_s: 0.5, max_force: 60}
parts:
  - {name: peg, at: PEG, size: [20, 20, 60], grasp_tolerance: 10}
force:
  tip_stiffness: 10          # N/mm
  pinch_stiffness: 4         # N/mm
  surfaces:                  # at: the centre of the top face
    - {name: table, at: [600, 150, 250], size: [160, 160, 250]}
    - {name: block, at: [600, -150, 250], size: [160, 160, 250]}
  holes:
    - {name: hole, at: HOLE, diameter: 22, depth: 40}
floor_z: 0
