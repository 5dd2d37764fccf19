# Two UR5e with every motion time-scaled at 20 samples/s: the optimal scalings switch
# their acceleration between samples (0.995 -> 0 -> 0.995 of the limit), where a quintic
# between the samples overshoots the limit (tests of --rate-out's limit check).
name: ur ts
units: {length: m, angle: deg, mass: kg, time: s}
rate: 20
workcell:
  floor_z: 0.0
  robots:
    - name: left
      model: ur5e
      base: {position: [-0.55, 0, 0], euler: [0, 0, 0]}
      grasp: {position: [-0.22, 0, 0.03], euler: [0, 180, 0]}
      home: [0, -90, -100, 100, -90, 0]
      max_accel: 90
    - name: right
      model: ur5e
      base: {position: [0.55, 0, 0], euler: [180, 0, 0]}
      grasp: {position: [0.22, 0, 0.03], euler: [180, 180, 0]}
      home: [0, -90, -100, 100, -90, 0]
      max_accel: 90
  object: {name: tray, shape: box, size: [0.50, 0.34, 0.03], mass: 2.0,
           pose: {position: [0, 0, 0.25]}}
phases:
  - single: {approach: 0.08, time_scaling: fit, approach_time_scaling: optimal}
  - cooperation:
      time_scaling: optimal
      vias:
        - translate: [0, 0, 0.20]
        - rotate: {axis: [0, 0, 1], angle: 20}
  - return: {time_scaling: optimal}
