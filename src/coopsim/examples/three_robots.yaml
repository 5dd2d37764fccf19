# Three Rhino XR-3 arms carry one disc: the paper's method for more than two robots.
#
# The arms stand 120 degrees apart on a 45 cm circle, each facing the centre, and grasp
# the disc's top face 10 cm from its axis with the tool pointing straight down. A
# vertical tool axis lies in every vertical plane, so each 5-DOF arm can follow any
# translation of the disc and any turn about the vertical: the disc is lifted 12 cm,
# turned 60 degrees about the vertical through its centre, and set down 4 cm above its
# start height.
name: Three arms carry a disc
units: {length: cm, angle: deg, mass: kg, time: s}
rate: 100
workcell:
  floor_z: 0.0
  robots:
    - name: armA
      model: rhino_xr3
      base: {position: [0.0, 45.0, 0], euler: [-90, 0, 0]}   # facing the centre
      grasp: {position: [0.0, 10.0, 2.0], euler: [90, 0, 180]}   # tool down, x radial
      home: [0, -60, 60, 0, 0]
      color: "#9467bd"
    - name: armB
      model: rhino_xr3
      base: {position: [-38.971, -22.5, 0], euler: [30, 0, 0]}   # facing the centre
      grasp: {position: [-8.6603, -5.0, 2.0], euler: [210, 0, 180]}   # tool down, x radial
      home: [0, -60, 60, 0, 0]
      color: "#8c564b"
    - name: armC
      model: rhino_xr3
      base: {position: [38.971, -22.5, 0], euler: [150, 0, 0]}   # facing the centre
      grasp: {position: [8.6603, -5.0, 2.0], euler: [330, 0, 180]}   # tool down, x radial
      home: [0, -60, 60, 0, 0]
      color: "#17becf"
  object:
    name: disc
    shape: cylinder
    size: [12, 4]          # cm: radius 12, height 4 (axis along the object's z)
    mass: 1.2
    pose: {position: [0, 0, 6]}   # on a 4 cm stand
phases:
  - single:
      approach: 4.0
      duration: 3.0
      approach_duration: 2.0
  - cooperation:
      rotation: euler
      mode: blend          # pass the via points without stopping
      blend_time: 0.8
      vias:
        - name: lifted
          translate: [0, 0, 12]
          duration: 3.0
        - name: turned
          rotate: {axis: [0, 0, 1], angle: 60}
          duration: 4.0
        - name: set_down
          translate: [0, 0, -8]
          duration: 2.5
  - release: {duration: 0.5}
  - retreat: {distance: 4.0, duration: 2.0}
  - return: {duration: 5.0}
