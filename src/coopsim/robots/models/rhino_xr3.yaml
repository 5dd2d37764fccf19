# Rhino XR-3: 5 revolute joints (waist, shoulder, elbow, tool pitch, tool roll).
#
# DH table: standard convention, from R. J. Schilling, "Fundamentals of Robotics:
# Analysis and Control" (1990), pp. 62-64, as reproduced by several independent
# public codes (inch figures 10.25, 9, 9, 0.375, 6.625 in converted to cm).
# Check: at q = 0 the tool tip is at (46.67, 0, 9.21) cm, tool axis pointing down.
#
# Drive data: vendor's XR-3/XR-4 motor-encoder page. Total reductions 262:1 (waist),
# 524:1 (shoulder, elbow, pitch), 384:1 (roll). Counts below are per MOTOR turn for
# the Mark IV controller (quadrature); the Mark III controller sees a quarter of
# them (e.g. waist: Mark III 1572 counts per joint turn, Mark IV 6288).
#
# ASSUMED: joint limits and speed limits (no authoritative figures are published).
# ASSUMED: acceleration limits (180 deg/s^2, a gentle ramp for an educational arm) and the
# torque limits: a motor torque of 25 mN m at each motor shaft (a small DC gearmotor's
# continuous torque; no figure is published) times the vendor's total reduction, i.e.
# 6.55 N m (waist), 13.1 N m (shoulder, elbow, pitch), 9.6 N m (roll) at the joint.
# ESTIMATED: link masses, centres of mass and inertias (aluminium links of the DH
# lengths with the motors at the joints); capsule radii roughly match the real arm.
name: Rhino XR-3
units: {length: cm, angle: deg, mass: kg}
convention: standard
notes: >
  DH from Schilling (1990); drive data from the vendor's encoder page (Mark IV counts).
  Joint limits, speeds, accelerations and motor torques ASSUMED; masses and inertias
  ESTIMATED.
tool:
  length: 0.0      # the DH table's d5 already reaches the tool tip
  radius: 2.0
joints:
  - name: waist
    dh: {theta: 0, d: 26.04, a: 0, alpha: -90}
    limits: {min: -180, max: 180}          # assumed
    max_speed: 60                          # deg/s, assumed
    max_accel: 180                         # deg/s^2, assumed
    drive: {gear_ratio: 262, encoder_counts_per_motor_rev: 24,
            motor_torque: 0.025}           # N m at the motor, assumed
    link:                                  # estimated: body and shoulder motors
      mass: 2.5
      com: [0, 8.0, 0]
      inertia: [69.0, 31.0, 69.0, 0, 0, 0]   # [ixx, iyy, izz, ixy, iyz, ixz] in kg cm^2 (file units)
      radius: 5.0
  - name: shoulder
    dh: {theta: 0, d: 0, a: 22.86, alpha: 0}
    limits: {min: -150, max: 60}           # assumed
    max_speed: 60
    max_accel: 180
    drive: {gear_ratio: 524, encoder_counts_per_motor_rev: 24, motor_torque: 0.025}
    link:                                  # estimated: upper arm with elbow motor
      mass: 1.2
      com: [-11.43, 0, 0]
      inertia: [6.0, 55.0, 55.0, 0, 0, 0]
      radius: 4.0
  - name: elbow
    dh: {theta: 0, d: 0, a: 22.86, alpha: 0}
    limits: {min: -165, max: 165}          # assumed
    max_speed: 60
    max_accel: 180
    drive: {gear_ratio: 524, encoder_counts_per_motor_rev: 24, motor_torque: 0.025}
    link:                                  # estimated: forearm with wrist motors
      mass: 0.9
      com: [-11.43, 0, 0]
      inertia: [4.0, 40.0, 40.0, 0, 0, 0]
      radius: 3.5
  - name: tool_pitch
    dh: {theta: 0, d: 0, a: 0.95, alpha: -90}
    limits: {min: -270, max: 270}          # assumed (the pitch gear train has no hard stop near 180)
    max_speed: 60
    max_accel: 180
    drive: {gear_ratio: 524, encoder_counts_per_motor_rev: 24, motor_torque: 0.025}
    link:                                  # estimated: wrist housing
      mass: 0.3
      com: [0, 0, 0]
      inertia: [2.0, 2.0, 2.0, 0, 0, 0]
      radius: 3.0
  - name: tool_roll
    dh: {theta: 0, d: 16.83, a: 0, alpha: 0}
    limits: {min: -270, max: 270}          # assumed
    max_speed: 90
    max_accel: 180
    drive: {gear_ratio: 384, encoder_counts_per_motor_rev: 12, motor_torque: 0.025}
    link:                                  # estimated: hand and gripper
      mass: 0.5
      com: [0, 0, -6.0]
      inertia: [12.0, 12.0, 2.0, 0, 0, 0]
      radius: 2.5
