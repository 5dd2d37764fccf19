# The paper's Example 2 (Table 4): two Rhino XR-3 arms carry a 30 x 20 cm plate, with
# grasps other than Example 1's.
#
# Correction of a misprint: Table 4 prints robot 2's grasp as
#     -1 0 0 0 / 0 0 1 -11.0 / 0 -1 0 0
# whose rotation has determinant -1 (a reflection, not a rotation). With the first row
# 1 0 0 0 (one dropped sign) it mirrors robot 1's grasp across the plate's x-z plane:
# both grippers hold the plate's long edges, pointing at each other. The as-printed
# matrix is kept in the tests to prove the loader rejects it.
#
# Choices the paper leaves open (it gives neither the start pose nor the motion):
# - Both grasp points lie on the object's y axis and both tool axes point along it. A
#   turn about that line (the object's y axis) keeps both tool axes fixed, so each arm
#   only rolls its tool: that motion stays within both 5-DOF arms' reach. The plate is
#   lifted, tilted 60 degrees about that line, and moved 4 cm toward robot 2.
# - The plate starts flat, its centre at (65, 4, 10) cm on a stand, in the plane x = 65 cm
#   that holds both base axes.
name: Paper example 2 - carry and tilt a 30 x 20 cm plate
units: {length: cm, angle: deg, mass: kg, time: s}
rate: 100
workcell:
  floor_z: 0.0
  robots:
    - name: robot1
      model: rhino_xr3
      base:                # Table 4
        - [ 0, 1, 0, 65.0]
        - [-1, 0, 0, 45.5]
        - [ 0, 0, 1,  2.0]
      grasp:               # Table 4
        - [-1,  0,  0,  0.0]
        - [ 0,  0, -1, 11.0]
        - [ 0, -1,  0,  0.0]
      home: [0, -60, 90, 150, 90]   # arm already folded toward the plate
      color: "#2ca02c"
    - name: robot2
      model: rhino_xr3
      base:                # Table 4
        - [0, -1, 0,  65.0]
        - [1,  0, 0, -40.5]
        - [0,  0, 1,   2.0]
      grasp:               # Table 4, corrected (see above)
        - [1,  0, 0,   0.0]
        - [0,  0, 1, -11.0]
        - [0, -1, 0,   0.0]
      home: [0, -60, 90, 150, 90]   # arm already folded toward the plate
      color: "#d62728"
  object:
    name: plate
    shape: plate
    size: [30, 20, 1]      # cm: 30 along the object's x, 20 along y, 1 thick
    mass: 0.8              # kg (not given by the paper)
    pose: {position: [65, 4, 10]}   # on a 9.5 cm stand
phases:
  - single:
      approach: 4.0
      duration: 4.0
      approach_duration: 2.0
  - cooperation:
      rotation: axis       # equivalent-axis interpolation: a turn about one fixed axis
      mode: stop
      vias:
        - name: lifted
          translate: [0, 0, 12]
          duration: 3.0
        - name: tilted
          rotate: {axis: [0, 1, 0], angle: 60}
          duration: 4.0
        - name: moved
          translate: [0, -4, 0]
          duration: 2.0
  - release: {duration: 0.5}
  - retreat: {distance: 4.0, duration: 2.0}
  - return: {duration: 4.0}
