# The paper's Example 1 (Table 3): two Rhino XR-3 arms lift a 30 cm bar 17 cm, then
# turn it 90 degrees.
#
# Frames are written as the paper prints them: 3x4 [R | p] rows, lengths in cm.
#
# Correction of a misprint: Table 3 prints robot 1's base as
#     -1 0 0 65.0 / 0 -1 0 45.5 / 0 0 -1 2.0
# whose rotation has determinant -1 (a reflection, not a rotation), so no robot base can
# have it. With the third row 0 0 1 2.0 (one dropped sign) both bases are the same
# 180-degree turn about z, standing on the table at height 2.0, like robot 2's. The
# as-printed matrix is kept in the tests to prove the loader rejects it.
#
# Choices the paper leaves open (it gives neither the object's start pose nor the axis of
# the turn):
# - A 5-DOF Rhino can only point its tool axis within the vertical plane through its base
#   axis. Both base axes lie in the plane x = 65 cm, so the object stays in that plane and
#   the 90-degree turn is about the x axis (the plane's normal): both tool axes then turn
#   within the plane and stay reachable.
# - Robot 1's grasp (Table 3) points its tool horizontally away from its own base, at the
#   bar's near end, so near the table its forearm must fold down beside its waist. The bar
#   therefore starts farther from robot 1: lying along y, its centre at (65, -6, 7) cm
#   (underside 5.5 cm above the table, on a stand). It is lifted 17 cm while it moves
#   14 cm toward robot 1, which keeps robot 1 within reach for the turn, where its tool
#   ends pointing down above the bar. This start pose and shift were found by planning a
#   grid of candidates and keeping one that is feasible everywhere: all joints within
#   their (assumed) limits and speed limits, no collision, smallest clearance 1.1 cm
#   (robot 1's waist and forearm, during the turn).
name: Paper example 1 - lift a bar 17 cm, turn it 90 degrees
units: {length: cm, angle: deg, mass: kg, time: s}
rate: 100                  # samples per second of the plan
workcell:
  floor_z: 0.0             # the table top
  robots:
    - name: robot1
      model: rhino_xr3
      base:                # Table 3, corrected (see above)
        - [-1,  0, 0, 65.0]
        - [ 0, -1, 0, 45.5]
        - [ 0,  0, 1,  2.0]
      grasp:               # Table 3: tool frame in the object frame
        - [ 0, 1,  0,  0.0]
        - [ 0, 0, -1, 11.0]
        - [-1, 0,  0,  0.0]
      start: [60, -90, 90, 0, 0]     # where the arm is when the task begins
      home: [90, -60, 60, 0, 0]      # arm turned toward the bar, raised, tool down
      color: "#1f77b4"
    - name: robot2
      model: rhino_xr3
      base:                # Table 3
        - [-1,  0, 0,  65.0]
        - [ 0, -1, 0, -40.5]
        - [ 0,  0, 1,   2.0]
      grasp:               # Table 3
        - [ 0, -1,  0,   0.0]
        - [-1,  0,  0, -13.0]
        - [ 0,  0, -1,  -1.0]
      start: [-60, -90, 90, 0, 0]
      home: [-90, -60, 60, 0, 0]
      color: "#ff7f0e"
  object:
    name: bar
    shape: box
    size: [3, 30, 3]       # cm, long axis along the object's y axis
    mass: 0.5              # kg (not given by the paper)
    inertia: [37.875, 0.75, 37.875]   # kg cm^2 about the centre: uniform box of that size
    pose: {position: [65, -6, 7]}  # object frame parallel to the reference frame
phases:
  - home: {duration: 2.0}
  - single:
      approach: 5.0        # cm: pre-grasp pose backed off along the tool axis
      duration: 5.0        # joint move home -> pre-grasp
      approach_duration: 2.0
  - cooperation:
      rotation: euler      # the paper's method: interpolate [position; Euler angles]
      convention: ZYX
      mode: stop           # decelerate into each via point, accelerate out of it
      vias:
        - name: lifted
          translate: [0, 14, 17]
          timing: {T1: 0.75, T2: 2.25, Tf: 3.0}
        - name: turned
          rotate: {axis: [1, 0, 0], angle: 90}
          timing: {T1: 2.0, T2: 6.0, Tf: 8.0}
  - release: {duration: 0.5}
  - retreat: {distance: 3.0, duration: 2.0}
  - return: {duration: 5.0}
