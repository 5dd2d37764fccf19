# seed: anchors, aliases, merge keys, blended via points with limits, an obstacle
# Base task of the bad-input tests (tests/data/bad_tasks.yaml): the paper's Example 1
# workcell (Table 3, corrected), at a low rate. Each bad case edits one line of it.
name: two rhinos
units: {length: cm, angle: deg, mass: kg, time: s}
rate: 20
leader: null
workcell:
  floor_z: 0.0
  obstacles:
    - &post {name: post, size: [4, 4, 10], pose: {position: [30, 0, 5]}}
    - {<<: *post, name: post2, pose: {position: [30, 20, 5]}}
  robots:
    - name: robot1
      model: rhino_xr3
      base:
        - [-1,  0, 0, 65.0]
        - [ 0, -1, 0, 45.5]
        - [ 0,  0, 1,  2.0]
      grasp:
        - [ 0, 1,  0,  0.0]
        - [ 0, 0, -1, 11.0]
        - [-1, 0,  0,  0.0]
      start: [60, -90, 90, 0, 0]
      home: [90, -60, 60, 0, 0]
    - name: robot2
      model: rhino_xr3
      base:
        - [-1,  0, 0,  65.0]
        - [ 0, -1, 0, -40.5]
        - [ 0,  0, 1,   2.0]
      grasp:
        - [ 0, -1,  0,   0.0]
        - [-1,  0,  0, -13.0]
        - [ 0,  0, -1,  -1.0]
      home: [-90, -60, 60, 0, 0]
  object:
    name: bar
    shape: box
    size: [3, 30, 3]
    mass: 0.5
    inertia: [37.875, 0.75, 37.875]
    pose: {position: [65, -6, 7]}
phases:
  - home: {duration: 2.0}
  - single: {approach: 5.0, duration: 5.0, approach_duration: 2.0}
  - cooperation:
      rotation: euler
      convention: ZYX
      mode: blend
      blend_time: 0.2
      vias:
        - name: lifted
          translate: [0, 14, 17]
          timing: {T1: 0.75, T2: 2.25, Tf: 3.0}
        - name: turned
          rotate: {axis: [1, 0, 0], angle: 90}
          timing: {w_max: 0.5, alpha_max: 0.5}
  - release: {duration: 0.5}
  - retreat: {distance: 3.0, duration: 2.0}
  - return: {duration: 5.0}
