# A mesh part carried off a mesh fixture: Example 2's motion (two Rhino XR-3 arms lift a
# plate 12 cm, tilt it 60 degrees about its y axis, move it 4 cm toward robot 2) with the
# plate and its stand given as mesh files (STL, lengths in cm like this file), made by
# meshes/make_meshes.py:
# - the part: a 30 x 20 x 1 cm plate with its corners chamfered 3 cm
#   (meshes/part_plate.stl), of a plastic of density 1.4 g/cm^3 (0.0014 kg/cm^3 in this
#   file's units): 0.81 kg; its inertia is that of the uniform solid (trimesh);
# - the fixture: a T-shaped stand (meshes/fixture_stand.stl) under the plate's centre, its
#   top 1 mm below the plate. The plate rests above it at the start and end poses,
#   is lifted off it and tilted over it; the check measures both with the meshes
#   (their convex hulls, see docs/interference.md).
# The grasps, bases and motion are Example 2's (see paper_example2.yaml for the choices).
name: Mesh part carried off a mesh fixture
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
    name: part
    shape: mesh
    mesh: meshes/part_plate.stl     # relative to this file; lengths in this file's unit
    density: 0.0014                 # kg/cm^3 (this file's units): 1.4 g/cm^3
    pose: {position: [65, 4, 10]}   # centre; its underside 1 mm above the stand
  obstacles:
    - name: stand
      mesh: meshes/fixture_stand.stl
      pose: {position: [65, 4, 0]}  # the middle of its foot's underside, on the table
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
