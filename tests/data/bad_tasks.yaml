# Bad-input cases for tests/fileio/test_fileio_task.py and tests/cli/test_cli_main.py.
# Each case edits tests/data/two_rhinos.yaml: `old` (must occur exactly once) becomes
# `new`. Expected: the error's field path, a literal part of its message, and its line:
# the first line of the edited text that contains `line` (searched after the first line
# containing `after`, when given). `field: null` for errors that belong to no field.
- id: missing-field
  old: "    mass: 0.5\n"
  new: ""
  field: workcell.object.mass
  message: "missing required field"
  line: "  object:"
- id: missing-model
  old: "      model: rhino_xr3\n      base:\n        - [-1,  0, 0, 65.0]\n"
  new: "      base:\n        - [-1,  0, 0, 65.0]\n"
  field: workcell.robots[0].model
  message: "missing required field"
  line: "    - name: robot1"
- id: wrong-shape-frame
  old: "        - [ 0, -1, 0, 45.5]\n"
  new: ""
  field: workcell.robots[0].base
  message: "a frame must be 3x4 [R | p] rows or a 4x4 matrix, got shape (2, 4)"
  line: "      base:"
- id: wrong-shape-size
  old: "size: [3, 30, 3]"
  new: "size: [3, 30]"
  field: workcell.object.size
  message: "expected 3 sizes ([lx, ly, lz]), got 2 values"
  line: "size: [3, 30]"
- id: unknown-model
  old: "      model: rhino_xr3\n      base:\n        - [-1,  0, 0,  65.0]\n"
  new: "      model: rhino_xr9\n      base:\n        - [-1,  0, 0,  65.0]\n"
  field: workcell.robots[1].model
  message: "unknown model 'rhino_xr9': not a file and not a shipped model"
  line: "model: rhino_xr9"
- id: reflection
  old: "        - [ 0,  0, 1,  2.0]\n"
  new: "        - [ 0,  0, -1,  2.0]\n"
  field: workcell.robots[0].base
  message: "determinant -1.000: a reflection, not a rotation"
  line: "      base:"
- id: not-orthonormal
  old: "[-1,  0, 0, 65.0]"
  new: "[-1,  0.1, 0, 65.0]"
  field: workcell.robots[0].base
  message: "not orthonormal"
  line: "      base:"
- id: non-finite-number
  old: "mass: 0.5"
  new: "mass: .nan"
  field: workcell.object.mass
  message: "non-finite number"
  line: "mass: .nan"
- id: non-finite-frame
  old: "[ 0, -1, 0, 45.5]"
  new: "[ 0, -1, 0, .inf]"
  field: workcell.robots[0].base
  message: "non-finite entry inf"
  line: "      base:"
- id: not-a-number
  old: "mass: 0.5"
  new: "mass: heavy"
  field: workcell.object.mass
  message: "valid number"
  line: "mass: heavy"
- id: negative-mass
  old: "mass: 0.5"
  new: "mass: -0.5"
  field: workcell.object.mass
  message: "mass must be positive, got -0.5"
  line: "mass: -0.5"
- id: negative-size
  old: "size: [3, 30, 3]"
  new: "size: [3, -30, 3]"
  field: workcell.object.size
  message: "sizes must be positive"
  line: "size: [3, -30, 3]"
- id: inertia-not-positive-definite
  old: "inertia: [37.875, 0.75, 37.875]"
  new: "inertia: [37.875, 0.75, -37.875]"
  field: workcell.object.inertia
  message: "inertia tensor must be positive definite"
  line: "    inertia:"
- id: inertia-indefinite-products
  # positive diagonal, but ixy = 6 > sqrt(ixx iyy) = 5.33: one eigenvalue < 0
  old: "inertia: [37.875, 0.75, 37.875]"
  new: "inertia: [37.875, 0.75, 37.875, 6, 0, 0]"
  field: workcell.object.inertia
  message: "inertia tensor must be positive definite"
  line: "    inertia:"
- id: inertia-not-symmetric
  old: "inertia: [37.875, 0.75, 37.875]"
  new: "inertia: [[37.875, 1, 0], [0, 0.75, 0], [0, 0, 37.875]]"
  field: workcell.object.inertia
  message: "inertia tensor must be symmetric"
  line: "    inertia:"
- id: unknown-leader
  old: "leader: null"
  new: "leader: robot3"
  field: leader
  message: "unknown robot 'robot3': the workcell has robot1, robot2"
  line: "leader: robot3"
- id: timing-T1-after-T2
  old: "{T1: 0.75, T2: 2.25, Tf: 3.0}"
  new: "{T1: 2.5, T2: 2.25, Tf: 3.0}"
  field: phases[2].cooperation.vias[0].timing.T1
  message: "timing out of order: T1 (2.5) must not exceed T2 (2.25)"
  line: "T1: 2.5"
- id: timing-T2-after-Tf
  old: "  - home: {duration: 2.0}"
  new: "  - home: {timing: {T1: 0.5, T2: 3.0, Tf: 2.0}}"
  field: phases[0].home.timing.T2
  message: "timing out of order: T2 (3) must not exceed Tf (2)"
  line: "  - home:"
- id: via-without-timing
  old: "          timing: {T1: 2.0, T2: 6.0, Tf: 8.0}\n"
  new: ""
  field: phases[2].cooperation.vias[1]
  message: "missing timing"
  line: "        - name: turned"
- id: zero-rotation-axis
  old: "axis: [1, 0, 0]"
  new: "axis: [0, 0, 0]"
  field: phases[2].cooperation.vias[1].rotate.axis
  message: "rotation axis must not be zero"
  line: "axis: [0, 0, 0]"
- id: yaml-syntax-error
  old: "      home: [90, -60, 60, 0, 0]\n"
  new: "      home: [90, -60, 60, 0, 0]]\n"
  field: null
  message: "YAML syntax error"
  line: "      home: [90, -60, 60, 0, 0]]"
- id: yaml-duplicate-key
  old: "rate: 20\n"
  new: "rate: 20\nrate: 50\n"
  field: null
  message: "YAML syntax error: duplicate key 'rate'"
  line: "rate: 50"
- id: misspelt-key
  old: "    mass: 0.5"
  new: "    mas: 0.5"
  field: workcell.object.mas
  message: "unknown field (check the spelling"
  line: "    mas: 0.5"
- id: misspelt-top-level-key
  old: "rate: 20"
  new: "rates: 20"
  field: rates
  message: "unknown field"
  line: "rates: 20"
- id: misspelt-robot-key
  old: "      start: [60"
  new: "      strat: [60"
  field: workcell.robots[0].strat
  message: "unknown field"
  line: "      strat:"
- id: misspelt-phase-option
  old: "approach_duration: 2.0"
  new: "approach_duraton: 2.0"
  field: phases[1].single.approach_duraton
  message: "unknown field (the single phase takes"
  line: "  - single:"
- id: duplicate-robot-name
  old: "    - name: robot2"
  new: "    - name: robot1"
  field: workcell.robots[1].name
  message: "duplicate robot name 'robot1'"
  line: "    - name: robot1"
  after: "home: [90, -60, 60, 0, 0]"
- id: home-outside-limits
  old: "home: [90, -60, 60, 0, 0]"
  new: "home: [90, -60, 170, 0, 0]"
  field: workcell.robots[0].home[2]
  message: "joint 3 (elbow) = 170 is outside its limits [-165, 165]"
  line: "home: [90, -60, 170, 0, 0]"
- id: start-outside-limits
  old: "start: [60, -90, 90, 0, 0]"
  new: "start: [60, 70, 90, 0, 0]"
  field: workcell.robots[0].start[1]
  message: "joint 2 (shoulder) = 70 is outside its limits [-150, 60]"
  line: "start: [60, 70, 90, 0, 0]"
- id: wrong-number-of-joint-values
  old: "home: [-90, -60, 60, 0, 0]"
  new: "home: [-90, -60, 60, 0]"
  field: workcell.robots[1].home
  message: "expected 5 joint values (the model 'Rhino XR-3' has 5 joints), got 4 values"
  line: "home: [-90, -60, 60, 0]"
- id: bad-euler-convention
  old: "convention: ZYX"
  new: "convention: ZXZX"
  field: phases[2].cooperation.convention
  message: "unknown Euler convention 'ZXZX'"
  line: "convention: ZXZX"
- id: bad-frame-euler-convention
  old: "pose: {position: [65, -6, 7]}"
  new: "pose: {position: [65, -6, 7], euler: [0, 0, 0], convention: zyq}"
  field: workcell.object.pose.convention
  message: "unknown Euler convention 'zyq'"
  line: "    pose:"
- id: unknown-frame-key
  old: "pose: {position: [65, -6, 7]}"
  new: "pose: {positon: [65, -6, 7]}"
  field: workcell.object.pose
  message: "unknown frame key 'positon'"
  line: "    pose:"
- id: phase-out-of-order
  old: "  - release: {duration: 0.5}\n  - retreat: {distance: 3.0, duration: 2.0}\n"
  new: "  - retreat: {distance: 3.0, duration: 2.0}\n  - release: {duration: 0.5}\n"
  field: phases[4]
  message: "phase 'release' cannot come after 'retreat'"
  line: "  - release:"
- id: phase-twice
  old: "  - return: {duration: 5.0}\n"
  new: "  - return: {duration: 5.0}\n  - return: {duration: 1.0}\n"
  field: phases[6]
  message: "phase 'return' appears twice"
  line: "  - return: {duration: 1.0}"
- id: unknown-phase
  old: "  - return: {duration: 5.0}"
  new: "  - go_home: {duration: 5.0}"
  field: phases[5]
  message: "unknown phase 'go_home'"
  line: "  - go_home:"
- id: missing-cooperation-phase
  old: "  - cooperation:\n      rotation: euler\n      convention: ZYX\n      mode: stop\n      vias:\n        - name: lifted\n          translate: [0, 14, 17]\n          timing: {T1: 0.75, T2: 2.25, Tf: 3.0}\n        - name: turned\n          rotate: {axis: [1, 0, 0], angle: 90}\n          timing: {T1: 2.0, T2: 6.0, Tf: 8.0}\n"
  new: ""
  field: phases
  message: "a task needs a cooperation phase"
  line: "phases:"
- id: unknown-unit
  old: "length: cm"
  new: "length: furlong"
  field: units.length
  message: "unknown length unit 'furlong'"
  line: "units:"
- id: via-speed-limit-without-accel-limit
  old: "{T1: 0.75, T2: 2.25, Tf: 3.0}"
  new: "{v_max: 5}"
  field: phases[2].cooperation.vias[0].timing.a_max
  message: "needed with v_max (without it the speed would jump)"
  line: "timing: {v_max: 5}"
- id: via-rotation-speed-limit-without-accel-limit
  old: "{T1: 2.0, T2: 6.0, Tf: 8.0}"
  new: "{w_max: 30}"
  field: phases[2].cooperation.vias[1].timing.alpha_max
  message: "needed with w_max (without it the speed would jump)"
  line: "timing: {w_max: 30}"
- id: via-rotation-with-only-position-limits
  old: "{T1: 2.0, T2: 6.0, Tf: 8.0}"
  new: "{v_max: 5, a_max: 10}"
  field: phases[2].cooperation.vias[1]
  message: "rotation moves 1.5708 rad but neither w_max nor alpha_max is given"
  line: "        - name: turned"
- id: via-accel-fraction-out-of-range
  old: "{T1: 0.75, T2: 2.25, Tf: 3.0}"
  new: "{duration: 3, accel_fraction: 0.9}"
  field: phases[2].cooperation.vias[0].timing.accel_fraction
  message: "accel_fraction must be within [0, 0.5], got 0.9"
  line: "timing: {duration: 3, accel_fraction: 0.9}"
- id: via-accel-fraction-without-duration
  old: "{T1: 0.75, T2: 2.25, Tf: 3.0}"
  new: "{T1: 0.75, T2: 2.25, Tf: 3.0, accel_fraction: 0.3}"
  field: phases[2].cooperation.vias[0].timing.accel_fraction
  message: "accel_fraction is only used with duration"
  line: "accel_fraction: 0.3"
- id: via-times-and-limits
  old: "{T1: 0.75, T2: 2.25, Tf: 3.0}"
  new: "{T1: 0.75, T2: 2.25, Tf: 3.0, v_max: 5, a_max: 10}"
  field: phases[2].cooperation.vias[0].timing.v_max
  message: "give either times (T1, T2, Tf) or duration, or limits, not both"
  line: "v_max: 5"
- id: via-duration-and-limits
  old: "{T1: 0.75, T2: 2.25, Tf: 3.0}"
  new: "{duration: 3, a_max: 10}"
  field: phases[2].cooperation.vias[0].timing.a_max
  message: "give either times (T1, T2, Tf) or duration, or limits, not both"
  line: "a_max: 10"
- id: via-times-and-duration
  old: "{T1: 0.75, T2: 2.25, Tf: 3.0}"
  new: "{T1: 0.75, T2: 2.25, Tf: 3.0, duration: 4}"
  field: phases[2].cooperation.vias[0].timing.duration
  message: "give either times (T1, T2, Tf) or duration, or limits, not both"
  line: "duration: 4"
- id: approach-timing-out-of-order
  old: "approach_duration: 2.0"
  new: "approach_timing: {T1: 3, T2: 1, Tf: 4}"
  field: phases[1].single.approach_timing.T1
  message: "timing out of order: T1 (3) must not exceed T2 (1)"
  line: "  - single:"
- id: approach-duration-and-timing
  old: "approach_duration: 2.0"
  new: "approach_duration: 2.0, approach_timing: {T1: 1, T2: 1, Tf: 2}"
  field: phases[1].single.approach_timing
  message: "give either approach_duration or approach_timing, not both"
  line: "  - single:"
- id: phase-duration-and-timing
  old: "  - home: {duration: 2.0}"
  new: "  - home: {duration: 2.0, timing: {T1: 0.5, T2: 1.5, Tf: 2.0}}"
  field: phases[0].home.timing
  message: "give either duration or timing, not both"
  line: "  - home:"
- id: phase-accel-fraction-without-duration
  old: "  - return: {duration: 5.0}"
  new: "  - return: {accel_fraction: 0.3}"
  field: phases[5].return.accel_fraction
  message: "accel_fraction is only used with duration"
  line: "  - return:"
- id: blend-time-with-stop-mode
  old: "      mode: stop\n"
  new: "      mode: stop\n      blend_time: 0.5\n"
  field: phases[2].cooperation.blend_time
  message: "blend_time needs mode: blend"
  line: "blend_time: 0.5"
- id: frame-convention-without-euler
  old: "pose: {position: [65, -6, 7]}"
  new: "pose: {position: [65, -6, 7], convention: ZYX}"
  field: workcell.object.pose.convention
  message: "convention is only used with euler angles"
  line: "    pose:"
- id: frame-convention-with-axis-angle
  old: "pose: {position: [65, -6, 7]}"
  new: "pose: {position: [65, -6, 7], axis_angle: [0, 0, 1, 90], convention: xyz}"
  field: workcell.object.pose.convention
  message: "convention is only used with euler angles"
  line: "    pose:"
- id: bad-color
  old: "      home: [90, -60, 60, 0, 0]\n"
  new: "      home: [90, -60, 60, 0, 0]\n      color: \"#zzzzzz\"\n"
  field: workcell.robots[0].color
  message: "color must be '#rrggbb' (# and 6 hex digits), got '#zzzzzz'"
  line: "      color:"
- id: short-color
  old: "      home: [90, -60, 60, 0, 0]\n"
  new: "      home: [90, -60, 60, 0, 0]\n      color: \"#fff\"\n"
  field: workcell.robots[0].color
  message: "color must be '#rrggbb' (# and 6 hex digits), got '#fff'"
  line: "      color:"
- id: rate-above-limit
  old: "rate: 20"
  new: "rate: 1e9"
  field: rate
  message: "rate 1e+09 samples/s is above the limit of 100000"
  line: "rate: 1e9"
- id: too-many-samples
  # the phases give 2 + 5 + 2 + (3 + 8) + 0.5 + 2 + 5 = 27.5 s: 1.375 million samples
  old: "rate: 20"
  new: "rate: 50000"
  field: rate
  message: "over the 27.5 s the phases give makes 1.38e+06 samples, more than the limit of 1000000"
  line: "rate: 50000"
