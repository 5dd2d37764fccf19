# The paper's Example 1 (Table 3), timed by coopsim: the same workcell, the same lift and
# turn as paper_example1.yaml, but every motion has `time_scaling: optimal` instead of
# hand-picked T1/T2/Tf or durations. coopsim finds the fastest timing that both Rhino XR-3
# arms can follow within their joints' speed, acceleration and torque limits (the shipped
# model's, all assumed: see robots/models/rhino_xr3.yaml), the bar's load shared between
# them, and reports per segment which joint of which robot binds, and where.
#
# The via points carry no timing: with time_scaling, a timing on a segment is an error.
# Compare: `coopsim run examples/paper_example1.yaml` (hand-timed) and this file.
#
# The rest of this file (frames, corrections, choices) is explained in paper_example1.yaml.
name: Paper example 1, fastest - the lift and turn timed by coopsim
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
  - home: {time_scaling: optimal}
  - single:
      approach: 5.0        # cm: pre-grasp pose backed off along the tool axis
      time_scaling: optimal            # joint move home -> pre-grasp
      approach_time_scaling: optimal   # the straight line in to the grasp
  - cooperation:
      rotation: euler      # the paper's method: interpolate [position; Euler angles]
      convention: ZYX
      mode: stop           # decelerate into each via point, accelerate out of it
      time_scaling: optimal   # time-optimal within all joints' limits, both robots at once
      vias:
        - name: lifted
          translate: [0, 14, 17]
        - name: turned
          rotate: {axis: [1, 0, 0], angle: 90}
  - release: {duration: 0.5}
  - retreat: {distance: 3.0, time_scaling: optimal}
  - return: {time_scaling: optimal}
