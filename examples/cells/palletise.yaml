# Palletising cell: parts arrive one after another at a chute (CHUTE, also named PICK-UP);
# input 12 is on while a part waits there. Each part is placed on a 3 x 4 pallet whose first
# place is the taught corner PALLET; the others are PALLET shifted by 60 mm steps along x and
# 80 mm steps along y (SHIFT, world axes). The program turns output 7 on when the pallet is
# full. The feeder below sends 12 parts: the first at 1 s, each next one 1.5 s after the
# previous one was picked up. Checked with IK for the PUMA 560 (tool down): every PALLET
# shift by (0..180 mm, 0..240 mm), and 0..100 mm above it, is reachable in one configuration
# with |theta5| >= 15 deg, so 4 x 4 as well as 3 x 4 layouts work.
armkit_cell: 1
name: palletise
robot: puma560
units: {length: mm, angle: deg}
locations:
  CHUTE:   [250, -600, 350, 0, 180, 0]    # grasp pose of a part at the chute's end
  PICK-UP: [250, -600, 350, 0, 180, 0]    # the same place, under the notes' name
  PALLET:  [520, -120, 400, 0, 180, 0]    # first place on the pallet (its corner)
  "#SAFE": [0, 90, -90, 0, 0, 0]
inputs:
  12: {sensor: CHUTE}                     # part waiting at the chute
gripper: {open_signal: 5, close_signal: 6, max_gap: 80, speed_s: 0.2, max_force: 100}
feeders:
  - {name: box, at: CHUTE, count: 12, size: [40, 40, 40], grasp_tolerance: 10,
     first: 1.0, interval: 1.5}
floor_z: 0
wait_timeout: 60
