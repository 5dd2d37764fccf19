# PUMA 560, standard DH, kinematics and dynamics as published in
# P. I. Corke, "A Robotics Toolbox for MATLAB" (1996) / roboticstoolbox-python
# `models.DH.Puma560` (Armstrong, Khatib & Burdick 1986 masses and inertias,
# centres of mass from Armstrong; motor inertia, gear ratios and friction from
# Corke & Armstrong-Helouvry 1994). Joint limits as in that model.
# Friction values there are referred to the motor; here they are referred to the
# joint (multiplied by the gear ratio, and by its square for viscous friction;
# Coulomb: mean of the two directions). Joint limits from Wang & Chen, IEEE T-RA 7(4) 1991.
# ASSUMED: encoder counts per motor turn (the model does not give them).
# ASSUMED: joint speed and acceleration limits (Corke's model has none; round values of
# the order Unimation quotes for the arm: 1 m/s at the tool).
# Torque limits: the peak joint torques 97.6, 186.4, 89.4, 24.2, 20.1, 21.3 N m commonly
# quoted for the PUMA 560 in the time-optimal control literature; not checked against a
# Unimation data sheet, so treat them as assumed too.
#
# Base frame: joint 1 has d1 = 0, as in Corke's 1996 table, so this model's base frame
# (frame 0) lies at the shoulder, on the waist axis at the height of joint 2's axis,
# not on the floor. roboticstoolbox-python's models.DH.Puma560 instead puts the shoulder
# 0.6718 m above its base (d1 = 0.6718 m there). To stand this arm on the floor, place
# its base frame (workcell.robots[*].base) 0.6718 m above the floor, or set this file's
# `base:` (DH frame 0 in the base frame) to 0.6718 m along z; the two FKs then agree.
name: PUMA 560
units: {length: m, angle: deg, mass: kg}
convention: standard
notes: >
  DH, masses, centres of mass, inertias, gear ratios and motor inertias as in
  Corke's Puma560 model; encoder resolution assumed (1000 counts per motor turn);
  joint speed and acceleration limits ASSUMED; torque limits as commonly quoted in the
  literature, not checked against a data sheet (treat as assumed).
  Base frame at the shoulder (d1 = 0); roboticstoolbox-python's Puma560 has
  d1 = 0.6718 m, its base that far below the shoulder.
tool:
  length: 0.0
  radius: 0.03
joints:
  - name: waist
    dh: {theta: 0, d: 0, a: 0, alpha: 90}
    limits: {min: -160, max: 160}
    max_speed: 110                         # deg/s, assumed
    max_accel: 300                         # deg/s^2, assumed
    max_torque: 97.6                       # N m (see the header)
    drive: {gear_ratio: 62.6111, encoder_counts_per_motor_rev: 1000, motor_inertia: 200.0e-6,
            viscous_friction: 5.80, coulomb_friction: 25.96}
    link: {mass: 0, com: [0, 0, 0], inertia: [0, 0.35, 0, 0, 0, 0], radius: 0.12}
  - name: shoulder
    dh: {theta: 0, d: 0, a: 0.4318, alpha: 0}
    limits: {min: -45, max: 225}
    max_speed: 110                         # deg/s, assumed
    max_accel: 300                         # deg/s^2, assumed
    max_torque: 186.4                       # N m (see the header)
    drive: {gear_ratio: 107.815, encoder_counts_per_motor_rev: 1000, motor_inertia: 200.0e-6,
            viscous_friction: 9.50, coulomb_friction: 10.62}
    link: {mass: 17.4, com: [-0.3638, 0.006, 0.2275], inertia: [0.13, 0.524, 0.539, 0, 0, 0],
           radius: 0.09}
  - name: elbow
    dh: {theta: 0, d: 0.15005, a: 0.0203, alpha: -90}
    limits: {min: -225, max: 45}
    max_speed: 140                         # deg/s, assumed
    max_accel: 300                         # deg/s^2, assumed
    max_torque: 89.4                       # N m (see the header)
    drive: {gear_ratio: 53.7063, encoder_counts_per_motor_rev: 1000, motor_inertia: 200.0e-6,
            viscous_friction: 3.98, coulomb_friction: 6.36}
    link: {mass: 4.8, com: [-0.0203, -0.0141, 0.070], inertia: [0.066, 0.086, 0.0125, 0, 0, 0],
           radius: 0.07}
  - name: wrist_1
    dh: {theta: 0, d: 0.4318, a: 0, alpha: 90}
    limits: {min: -110, max: 170}
    max_speed: 280                         # deg/s, assumed
    max_accel: 600                         # deg/s^2, assumed
    max_torque: 24.2                       # N m (see the header)
    drive: {gear_ratio: 76.0364, encoder_counts_per_motor_rev: 1000, motor_inertia: 33.0e-6,
            viscous_friction: 0.412, coulomb_friction: 1.07}
    link: {mass: 0.82, com: [0, 0.019, 0], inertia: [1.8e-3, 1.3e-3, 1.8e-3, 0, 0, 0],
           radius: 0.05}
  - name: wrist_2
    dh: {theta: 0, d: 0, a: 0, alpha: -90}
    limits: {min: -100, max: 100}
    max_speed: 280                         # deg/s, assumed
    max_accel: 600                         # deg/s^2, assumed
    max_torque: 20.1                       # N m (see the header)
    drive: {gear_ratio: 71.923, encoder_counts_per_motor_rev: 1000, motor_inertia: 33.0e-6,
            viscous_friction: 0.427, coulomb_friction: 0.85}
    link: {mass: 0.34, com: [0, 0, 0], inertia: [0.3e-3, 0.4e-3, 0.3e-3, 0, 0, 0],
           radius: 0.04}
  - name: wrist_3
    dh: {theta: 0, d: 0, a: 0, alpha: 0}
    limits: {min: -266, max: 266}
    max_speed: 280                         # deg/s, assumed
    max_accel: 600                         # deg/s^2, assumed
    max_torque: 21.3                       # N m (see the header)
    drive: {gear_ratio: 76.686, encoder_counts_per_motor_rev: 1000, motor_inertia: 33.0e-6,
            viscous_friction: 0.216, coulomb_friction: 0.56}
    link: {mass: 0.09, com: [0, 0, 0.032], inertia: [0.15e-3, 0.15e-3, 0.04e-3, 0, 0, 0],
           radius: 0.03}
