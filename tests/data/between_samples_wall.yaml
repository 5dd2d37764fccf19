# A collision seen only between samples: the paper's Example 1 (see
# src/coopsim/examples/paper_example1.yaml for its choices) at 1 sample per second, with a
# thin wall (0.5 mm thick) that robot 1's tool crosses between the samples at 0 and 1 s
# while it moves home. At every sample every distance is positive (the smallest, 0.23 cm,
# robot 1's elbow to the wall at 1 s); halfway between the first two samples the tool is
# 1.57 cm deep in the wall.
name: Thin wall crossed between samples
units: {length: cm, angle: deg, mass: kg, time: s}
rate: 1                  # samples per second of the plan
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
  obstacles:
    - {name: wall, pose: {position: [55.5, 21.7, 45]}, size: [2, 0.05, 4]}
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
