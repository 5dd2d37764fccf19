# Two UR5e-class arms carry a tray (URDF models: the shipped ur5e.urdf, written from
# Universal Robots' published DH table; closed-form UR IK, all eight branches).
#
# The arms stand 1.1 m apart facing each other and grasp the tray's short edges from
# above (tool pointing down). The tray is lifted 20 cm, carried 15 cm sideways while
# turning 20 degrees about the vertical, and set down 5 cm above its start.
name: Two UR5e carry a tray
units: {length: m, angle: deg, mass: kg, time: s}
rate: 100
workcell:
  floor_z: 0.0
  robots:
    - name: left
      model: ur5e
      base: {position: [-0.55, 0, 0], euler: [0, 0, 0]}
      grasp: {position: [-0.22, 0, 0.03], euler: [0, 180, 0]}    # tool down, on the edge
      home: [0, -90, -100, 100, -90, 0]
      color: "#1f77b4"
    - name: right
      model: ur5e
      base: {position: [0.55, 0, 0], euler: [180, 0, 0]}
      grasp: {position: [0.22, 0, 0.03], euler: [180, 180, 0]}   # tool down, on the edge
      home: [0, -90, -100, 100, -90, 0]
      color: "#ff7f0e"
  object:
    name: tray
    shape: box
    size: [0.50, 0.34, 0.03]
    mass: 2.0
    pose: {position: [0, 0, 0.25]}       # on a stand
phases:
  - single:
      approach: 0.08
      duration: 3.0
      approach_duration: 1.5
  - cooperation:
      rotation: euler
      mode: blend
      blend_time: 0.6
      vias:
        - name: lifted
          translate: [0, 0, 0.20]
          duration: 2.0
        - name: carried
          translate: [0, 0.15, 0]
          rotate: {axis: [0, 0, 1], angle: 20}
          duration: 3.0
        - name: set_down
          translate: [0, 0, -0.15]
          duration: 2.0
  - release: {duration: 0.5}
  - retreat: {distance: 0.08, duration: 1.5}
  - return: {duration: 3.0}
