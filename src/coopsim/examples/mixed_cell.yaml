# A mixed cell: a KUKA KR 6 R700-class arm (OPW geometry, closed-form OPW IK) and a
# UR5e-class arm (closed-form UR IK) carry a bar together. Both models are URDF files
# shipped with coopsim (kr6_r700.urdf, ur5e.urdf), written from the vendors' published
# kinematic tables.
#
# The arms stand 1.2 m apart facing each other; each grasps one end of the bar from
# above. The bar is lifted 15 cm, turned 25 degrees about the vertical while moving
# 10 cm sideways, and set down again.
name: KUKA and UR carry a bar
units: {length: m, angle: deg, mass: kg, time: s}
rate: 100
workcell:
  floor_z: 0.0
  robots:
    - name: kuka
      model: kr6_r700
      base: {position: [-0.60, 0, 0], euler: [0, 0, 0]}
      grasp: {position: [0, 0, -0.22], euler: [0, 90, 0]}         # tool down, one end
      home: [0, -90, 90, 0, 90, 0]
      color: "#ff7f0e"
    - name: ur
      model: ur5e
      base: {position: [0.60, 0, 0], euler: [180, 0, 0]}
      grasp: {position: [0, 0, 0.22], euler: [0, 90, 0]}          # tool down, other end
      home: [0, -90, -100, 100, -90, 0]
      color: "#1f77b4"
  object:
    name: bar
    shape: cylinder
    size: [0.025, 0.5]                    # radius, length (along the object's z)
    mass: 1.5
    pose: {position: [0, 0, 0.30], euler: [0, 90, 0]}   # lying along x, on a stand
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
          translate: [0, 0, 0.15]
          duration: 2.0
        - name: turned
          translate: [0, 0.10, 0]
          rotate: {axis: [0, 0, 1], angle: 25}
          duration: 3.0
        - name: set_down
          translate: [0, 0, -0.12]
          duration: 2.0
  - release: {duration: 0.5}
  - retreat: {distance: 0.08, duration: 1.5}
  - return: {duration: 3.0}
