# Fuzz seed: the fields of the cooperation path and frames added later - a rotate of more
# than 180 deg, blend_radius, max_accel in a robot entry, orthonormalize with a rotation
# written to 4 digits - on the paper's Example 1 workcell.
name: turns, blends, rounded rotations
units: {length: cm, angle: deg, mass: kg, time: s}
rate: 20
leader: null
orthonormalize: true
workcell:
  floor_z: 0.0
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
      max_accel: [180, 180, 180, 360, null]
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
      max_accel: 240
  object:
    name: bar
    shape: box
    size: [3, 30, 3]
    mass: 0.5
    inertia: [37.875, 0.75, 37.875]
    pose: {position: [65, -6, 7], rotation: [[0.9998, -0.0175, 0], [0.0175, 0.9998, 0], [0, 0, 1]]}
phases:
  - home: {duration: 2.0}
  - single: {approach: 5.0, duration: 5.0, approach_duration: 2.0}
  - cooperation:
      rotation: euler
      convention: ZYX
      mode: blend
      blend_radius: 2.0
      vias:
        - name: lifted
          translate: [0, 14, 17]
          timing: {T1: 0.75, T2: 2.25, Tf: 3.0}
        - name: turned
          rotate: {axis: [0, 0, 1], angle: 200}
          timing: {T1: 2.0, T2: 6.0, Tf: 8.0}
  - release: {duration: 0.5}
  - retreat: {distance: 3.0, duration: 2.0}
  - return: {duration: 5.0}
