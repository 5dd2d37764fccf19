# A Stanford-type arm (RRPRRR: the third joint slides), written in millimetres, for the
# tests of prismatic joints in the file's length unit (plan.json's joint limits are SI).
# DH after Spong, Hutchinson and Vidyasagar's Stanford arm; limits, masses and inertias
# ASSUMED (round test values, not a real arm's).
name: Stanford arm (mm)
units: {length: mm, angle: deg, mass: kg}
convention: standard
notes: test model; every limit and mass ASSUMED
tool: {length: 0, radius: 20}
joints:
  - name: waist
    dh: {theta: 0, d: 400, a: 0, alpha: -90}
    limits: {min: -170, max: 170}
    max_speed: 90
    max_accel: 300
    link: {mass: 8, com: [0, 0, 0], inertia: [80000, 80000, 60000, 0, 0, 0], radius: 60}
  - name: shoulder
    dh: {theta: 0, d: 154, a: 0, alpha: 90}
    limits: {min: -170, max: 170}
    max_speed: 90
    max_accel: 300
    link: {mass: 5, com: [0, 0, 0], inertia: [40000, 40000, 30000, 0, 0, 0], radius: 50}
  - name: slide
    type: prismatic
    dh: {theta: 0, d: 0, a: 0, alpha: 0}
    limits: {min: 200, max: 900}           # mm
    max_speed: 500                         # mm/s = 0.5 m/s
    max_accel: 1000                        # mm/s^2 = 1 m/s^2
    link: {mass: 3, com: [0, 0, -150], inertia: [30000, 30000, 2000, 0, 0, 0], radius: 40}
  - name: wrist_1
    dh: {theta: 0, d: 0, a: 0, alpha: -90}
    limits: {min: -170, max: 170}
    max_speed: 120
    max_accel: 400
    link: {mass: 1, com: [0, 0, 0], inertia: [1000, 1000, 1000, 0, 0, 0], radius: 30}
  - name: wrist_2
    dh: {theta: 0, d: 0, a: 0, alpha: 90}
    limits: {min: -120, max: 120}
    max_speed: 120
    max_accel: 400
    link: {mass: 1, com: [0, 0, 0], inertia: [1000, 1000, 1000, 0, 0, 0], radius: 30}
  - name: wrist_3
    dh: {theta: 0, d: 100, a: 0, alpha: 0}
    limits: {min: -170, max: 170}
    max_speed: 120
    max_accel: 400
    link: {mass: 0.5, com: [0, 0, 0], inertia: [500, 500, 500, 0, 0, 0], radius: 25}
