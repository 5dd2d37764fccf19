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

# --- classes added with the hardening work: hostile values, names, files, limits ---
- id: bool-mass
  old: 'mass: 0.5'
  new: 'mass: true'
  field: workcell.object.mass
  message: a boolean
  line: 'mass: true'
- id: mass-out-of-range
  old: 'mass: 0.5'
  new: 'mass: 1.0e+300'
  field: workcell.object.mass
  message: out of range
  line: 'mass: 1.0e+300'
- id: rate-nan
  old: 'rate: 20'
  new: 'rate: .nan'
  field: rate
  message: non-finite number
  line: 'rate: .nan'
- id: rate-zero
  old: 'rate: 20'
  new: 'rate: 0'
  field: rate
  message: must be positive
  line: 'rate: 0'
- id: rate-below-lowest
  old: 'rate: 20'
  new: 'rate: 0.5'
  field: rate
  message: below the lowest rate
  line: 'rate: 0.5'
- id: rate-boolean
  old: 'rate: 20'
  new: 'rate: yes'
  field: rate
  message: a boolean
  line: 'rate: yes'
- id: rate-text
  old: 'rate: 20'
  new: 'rate: fast'
  field: rate
  message: valid number
  line: 'rate: fast'
- id: rate-list
  old: 'rate: 20'
  new: 'rate: [20]'
  field: rate
  message: valid number
  line: 'rate: [20]'
- id: speed-fraction-above-one
  old: 'rate: 20

    '
  new: 'rate: 20

    speed_fraction: 2

    '
  field: speed_fraction
  message: within (0, 1]
  line: 'speed_fraction: 2'
- id: speed-fraction-zero
  old: 'rate: 20

    '
  new: 'rate: 20

    speed_fraction: 0

    '
  field: speed_fraction
  message: must be positive
  line: 'speed_fraction: 0'
- id: manipulability-negative
  old: 'rate: 20

    '
  new: 'rate: 20

    manipulability_min: -1

    '
  field: manipulability_min
  message: must not be negative
  line: manipulability_min
- id: units-not-mapping
  old: 'units: {length: cm, angle: deg, mass: kg, time: s}'
  new: 'units: cm'
  field: units
  message: valid dictionary
  line: 'units: cm'
- id: unknown-unit-kind
  old: 'time: s}'
  new: 'time: s, force: N}'
  field: units.force
  message: unknown unit kind 'force'
  line: 'units:'
- id: unknown-angle-unit
  old: 'angle: deg'
  new: 'angle: grad'
  field: units.angle
  message: unknown angle unit 'grad'
  line: 'units:'
- id: unit-as-list
  old: 'length: cm,'
  new: 'length: [cm],'
  field: units.length
  message: unknown length unit ['cm']
  line: 'units:'
- id: unknown-time-unit
  old: 'time: s}'
  new: 'time: h}'
  field: units.time
  message: unknown time unit 'h'
  line: 'units:'
- id: robot-name-empty
  old: 'name: robot1'
  new: 'name: '''''
  field: workcell.robots[0].name
  message: must not be empty
  line: 'name: '''''
- id: robot-name-newline
  old: 'name: robot1'
  new: 'name: "robot\n1"'
  field: workcell.robots[0].name
  message: control characters
  line: 'name: "robot'
- id: robot-name-escape-sequence
  old: 'name: robot1'
  new: 'name: "\e[31mrobot1"'
  field: workcell.robots[0].name
  message: control characters, got '\x1b[31mrobot1'
  line: 'name: "\e'
- id: robot-name-osc-sequence
  old: 'name: robot1'
  new: 'name: "\e]0;title\a"'
  field: workcell.robots[0].name
  message: control characters
  line: 'name: "\e]'
- id: robot-name-dot
  old: 'name: robot1'
  new: 'name: robot.1'
  field: workcell.robots[0].name
  message: must not contain '.'
  line: 'name: robot.1'
- id: robot-name-bracket
  old: 'name: robot2'
  new: 'name: ''r[2]'''
  field: workcell.robots[1].name
  message: must not contain '['
  line: 'name: ''r[2]'''
- id: robot-name-too-long
  old: 'name: robot2'
  new: 'name: rrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrr'
  field: workcell.robots[1].name
  message: too long (at most 64)
  line: 'name: rrrr'
- id: robot-name-not-text
  old: 'name: robot2'
  new: 'name: [robot2]'
  field: workcell.robots[1].name
  message: valid string
  line: 'name: [robot2]'
- id: object-name-tab
  old: 'name: bar'
  new: 'name: "bar\tx"'
  field: workcell.object.name
  message: control characters
  line: 'name: "bar'
- id: task-name-too-long
  old: 'name: two rhinos'
  new: 'name: xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx'
  field: name
  message: too long (at most 200)
  line: 'name: xxx'
- id: via-name-bell
  old: '- name: lifted'
  new: '- name: "lifted\a"'
  field: phases[2].cooperation.vias[0].name
  message: control characters
  line: '- name: "lifted'
- id: via-name-empty
  old: '- name: turned'
  new: '- name: '' '''
  field: phases[2].cooperation.vias[1].name
  message: must not be empty
  line: '- name: '' '''
- id: grasp-out-of-range
  old: '[ 0, 1,  0,  0.0]'
  new: '[ 0, 1,  0,  1.0e+300]'
  field: workcell.robots[0].grasp
  message: out of range
  line: '      grasp:'
- id: base-boolean-entry
  old: '[-1,  0, 0, 65.0]'
  new: '[-1,  0, 0, true]'
  field: workcell.robots[0].base
  message: a frame must be 3x4
  line: '      base:'
- id: base-text
  old: "        - [ 0, -1, 0, 45.5]\n        - [ 0,  0, 1,  2.0]\n"
  new: "        - [ 0, -1, 0, 45.5]\n        - [ 0,  0, 1,  two]\n"
  field: workcell.robots[0].base
  message: a frame must be 3x4
  line: '      base:'
- id: pose-position-nan
  old: 'pose: {position: [65, -6, 7]}'
  new: 'pose: {position: [65, -6, .nan]}'
  field: workcell.object.pose.position
  message: non-finite
  line: 'pose:'
- id: pose-position-short
  old: 'pose: {position: [65, -6, 7]}'
  new: 'pose: {position: [65, -6]}'
  field: workcell.object.pose.position
  message: shape (3,)
  line: 'pose:'
- id: pose-two-rotations
  old: 'pose: {position: [65, -6, 7]}'
  new: 'pose: {position: [65, -6, 7], euler: [0, 0, 0], quaternion: [0, 0, 0, 1]}'
  field: workcell.object.pose
  message: give only one rotation
  line: 'pose:'
- id: pose-zero-quaternion
  old: 'pose: {position: [65, -6, 7]}'
  new: 'pose: {position: [65, -6, 7], quaternion: [0, 0, 0, 0]}'
  field: workcell.object.pose.quaternion
  message: zero quaternion cannot be normalised
  line: 'pose:'
- id: pose-zero-axis
  old: 'pose: {position: [65, -6, 7]}'
  new: 'pose: {position: [65, -6, 7], axis_angle: [0, 0, 0, 1]}'
  field: workcell.object.pose.axis_angle
  message: axis must not be zero
  line: 'pose:'
- id: pose-rotation-reflection
  old: 'pose: {position: [65, -6, 7]}'
  new: 'pose: {position: [65, -6, 7], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}'
  field: workcell.object.pose.rotation
  message: reflection
  line: 'pose:'
- id: pose-rotation-four-digits
  old: 'pose: {position: [65, -6, 7]}'
  new: 'pose: {position: [65, -6, 7], rotation: [[0.7071, -0.7071, 0], [0.7071, 0.7071, 0], [0, 0, 1]]}'
  field: workcell.object.pose.rotation
  message: not orthonormal
  line: 'pose:'
- id: pose-not-a-frame
  old: 'pose: {position: [65, -6, 7]}'
  new: 'pose: 12'
  field: workcell.object.pose
  message: a frame must be
  line: 'pose: 12'
- id: object-com-short
  old: '    mass: 0.5

    '
  new: "    mass: 0.5\n    com: [1, 2]\n"
  field: workcell.object.com
  message: expected 3 values
  line: 'com: [1, 2]'
- id: gravity-short
  old: '  floor_z: 0.0

    '
  new: "  floor_z: 0.0\n  gravity: [0, 0]\n"
  field: workcell.gravity
  message: expected 3 values
  line: 'gravity:'
- id: floor-text
  old: 'floor_z: 0.0'
  new: 'floor_z: low'
  field: workcell.floor_z
  message: valid number
  line: 'floor_z: low'
- id: obstacle-negative-size
  old: '  floor_z: 0.0

    '
  new: "  floor_z: 0.0\n  obstacles:\n    - {name: post, size: [1, -1, 1]}\n"
  field: workcell.obstacles[0].size
  message: sizes must be positive
  line: '- {name: post'
- id: obstacle-missing-name
  old: '  floor_z: 0.0

    '
  new: "  floor_z: 0.0\n  obstacles:\n    - {size: [1, 1, 1]}\n"
  field: workcell.obstacles[0].name
  message: missing required field
  line: '- {size'
- id: obstacle-name-empty
  old: '  floor_z: 0.0

    '
  new: "  floor_z: 0.0\n  obstacles:\n    - {name: '', size: [1, 1, 1]}\n"
  field: workcell.obstacles[0].name
  message: must not be empty
  line: '- {name: '''''
- id: obstacles-not-list
  old: '  floor_z: 0.0

    '
  new: "  floor_z: 0.0\n  obstacles: post\n"
  field: workcell.obstacles
  message: valid list
  line: 'obstacles: post'
- id: inertia-triangle-inequality
  old: 'inertia: [37.875, 0.75, 37.875]'
  new: 'inertia: [1, 1, 100]'
  field: workcell.object.inertia
  message: triangle inequality
  line: 'inertia: [1, 1, 100]'
- id: inertia-boolean
  old: 'inertia: [37.875, 0.75, 37.875]'
  new: 'inertia: [37.875, 0.75, true]'
  field: workcell.object.inertia
  message: a boolean
  line: 'inertia:'
- id: inertia-wrong-shape
  old: 'inertia: [37.875, 0.75, 37.875]'
  new: 'inertia: [1, 2]'
  field: workcell.object.inertia
  message: got shape (2,)
  line: 'inertia:'
- id: inertia-text
  old: 'inertia: [37.875, 0.75, 37.875]'
  new: 'inertia: heavy'
  field: workcell.object.inertia
  message: inertia must be numbers
  line: 'inertia: heavy'
- id: unknown-shape
  old: 'shape: box'
  new: 'shape: sphere'
  field: workcell.object.shape
  message: box
  line: 'shape: sphere'
- id: cylinder-with-three-sizes
  old: 'shape: box'
  new: 'shape: cylinder'
  field: workcell.object.size
  message: expected 2 sizes
  line: 'size:'
- id: home-boolean
  old: 'home: [90, -60, 60, 0, 0]'
  new: 'home: [90, -60, 60, 0, no]'
  field: workcell.robots[0].home[4]
  message: a boolean
  line: 'home: [90'
- id: home-not-list
  old: 'home: [90, -60, 60, 0, 0]'
  new: 'home: 90'
  field: workcell.robots[0].home
  message: valid list
  line: 'home: 90'
- id: start-nan
  old: 'start: [60, -90, 90, 0, 0]'
  new: 'start: [60, -90, .nan, 0, 0]'
  field: workcell.robots[0].start[2]
  message: non-finite
  line: 'start:'
- id: color-not-text
  old: 'home: [-90, -60, 60, 0, 0]

    '
  new: "home: [-90, -60, 60, 0, 0]\n      color: 123456\n"
  field: workcell.robots[1].color
  message: valid string
  line: 'color: 123456'
- id: model-empty
  old: "      model: rhino_xr3\n      base:\n        - [-1,  0, 0, 65.0]\n"
  new: "      model: ''\n      base:\n        - [-1,  0, 0, 65.0]\n"
  field: workcell.robots[0].model
  message: empty model name
  line: 'model: '''''
- id: model-is-a-directory
  old: "      model: rhino_xr3\n      base:\n        - [-1,  0, 0, 65.0]\n"
  new: "      model: '.'\n      base:\n        - [-1,  0, 0, 65.0]\n"
  field: workcell.robots[0].model
  message: is a directory, not a file
  line: 'model: ''.'''
- id: model-is-a-device
  old: "      model: rhino_xr3\n      base:\n        - [-1,  0, 0, 65.0]\n"
  new: "      model: /dev/zero\n      base:\n        - [-1,  0, 0, 65.0]\n"
  field: workcell.robots[0].model
  message: is a character device, not a regular file
  line: 'model: /dev/zero'
- id: model-nul-byte
  old: "      model: rhino_xr3\n      base:\n        - [-1,  0, 0, 65.0]\n"
  new: "      model: \"arm\\0.yaml\"\n      base:\n        - [-1,  0, 0, 65.0]\n"
  field: workcell.robots[0].model
  message: NUL byte
  line: 'model: "arm'
- id: model-name-too-long
  old: "      model: rhino_xr3\n      base:\n        - [-1,  0, 0, 65.0]\n"
  new: "      model: mmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmm\n      base:\n        - [-1,  0, 0, 65.0]\n"
  field: workcell.robots[0].model
  message: not a file and not a shipped model
  line: 'model: mmm'
- id: leader-not-text
  old: 'leader: null'
  new: 'leader: [robot1]'
  field: leader
  message: valid string
  line: 'leader: [robot1]'
- id: home-duration-negative
  old: 'home: {duration: 2.0}'
  new: 'home: {duration: -2.0}'
  field: phases[0].home.duration
  message: must not be negative
  line: 'home: {duration: -2.0}'
- id: home-duration-boolean
  old: 'home: {duration: 2.0}'
  new: 'home: {duration: true}'
  field: phases[0].home.duration
  message: a boolean
  line: 'home: {duration: true}'
- id: home-duration-infinite
  old: 'home: {duration: 2.0}'
  new: 'home: {duration: .inf}'
  field: phases[0].home.duration
  message: non-finite
  line: 'home: {duration: .inf}'
- id: home-accel-fraction-out-of-range
  old: 'home: {duration: 2.0}'
  new: 'home: {duration: 2.0, accel_fraction: 0.9}'
  field: phases[0].home.accel_fraction
  message: within [0, 0.5]
  line: 'home: {'
- id: home-unknown-field
  old: 'home: {duration: 2.0}'
  new: 'home: {duration: 2.0, speed: 1}'
  field: phases[0].home.speed
  message: unknown field
  line: 'home: {'
- id: phase-options-not-mapping
  old: 'home: {duration: 2.0}'
  new: 'home: 2.0'
  field: phases[0].home
  message: phase options must be a mapping
  line: 'home: 2.0'
- id: phase-with-two-kinds
  old: '- home: {duration: 2.0}'
  new: '- {home: {duration: 2.0}, return: {}}'
  field: phases[0]
  message: each phase is a mapping with one key
  line: '- {home'
- id: home-timing-not-mapping
  old: 'home: {duration: 2.0}'
  new: 'home: {timing: 5}'
  field: phases[0].home.timing
  message: must be a mapping
  line: 'home: {timing: 5}'
- id: home-timing-unknown-key
  old: 'home: {duration: 2.0}'
  new: 'home: {timing: {T1: 0, T2: 1, Tf: 2, T3: 4}}'
  field: phases[0].home.timing.T3
  message: unknown field
  line: 'home: {'
- id: home-timing-missing-Tf
  old: 'home: {duration: 2.0}'
  new: 'home: {timing: {T1: 0, T2: 1}}'
  field: phases[0].home.timing.Tf
  message: missing required field
  line: 'home: {'
- id: approach-negative
  old: 'approach: 5.0'
  new: 'approach: -5.0'
  field: phases[1].single.approach
  message: must not be negative
  line: 'approach: -5.0'
- id: approach-text
  old: 'approach: 5.0'
  new: 'approach: far'
  field: phases[1].single.approach
  message: expected a number
  line: 'approach: far'
- id: approach-out-of-range
  old: 'approach: 5.0'
  new: 'approach: 1.0e+300'
  field: phases[1].single.approach
  message: out of range
  line: 'approach: 1.0e+300'
- id: approach-duration-negative
  old: 'approach_duration: 2.0'
  new: 'approach_duration: -2.0'
  field: phases[1].single.approach_duration
  message: must not be negative
  line: 'approach_duration: -2.0'
- id: retreat-distance-negative
  old: 'distance: 3.0'
  new: 'distance: -3.0'
  field: phases[4].retreat.distance
  message: must not be negative
  line: 'distance: -3.0'
- id: retreat-unknown-field
  old: 'distance: 3.0'
  new: 'distance: 3.0, speed: 2'
  field: phases[4].retreat.speed
  message: unknown field
  line: 'retreat:'
- id: release-duration-negative
  old: 'release: {duration: 0.5}'
  new: 'release: {duration: -1}'
  field: phases[3].release.duration
  message: must not be negative
  line: 'release:'
- id: release-unknown-field
  old: 'release: {duration: 0.5}'
  new: 'release: {duration: 0.5, distance: 1}'
  field: phases[3].release.distance
  message: unknown field
  line: 'release:'
- id: unknown-cooperation-mode
  old: 'mode: stop'
  new: 'mode: fast'
  field: phases[2].cooperation.mode
  message: mode must be stop or blend
  line: 'mode: fast'
- id: unknown-rotation-option
  old: 'rotation: euler'
  new: 'rotation: quaternion'
  field: phases[2].cooperation.rotation
  message: rotation must be euler or axis
  line: 'rotation: quaternion'
- id: via-not-mapping
  old: "        - name: lifted\n          translate: [0, 14, 17]\n          timing: {T1: 0.75, T2: 2.25, Tf: 3.0}\n"
  new: '        - 42

    '
  field: phases[2].cooperation.vias[0]
  message: a via point must be a mapping
  line: '- 42'
- id: via-pose-and-translate
  old: 'translate: [0, 14, 17]

    '
  new: "translate: [0, 14, 17]\n          pose: identity\n"
  field: phases[2].cooperation.vias[0]
  message: give either pose or translate
  line: '- name: lifted'
- id: via-nothing-to-reach
  old: '          translate: [0, 14, 17]

    '
  new: ''
  field: phases[2].cooperation.vias[0]
  message: missing pose
  line: '- name: lifted'
- id: rotate-missing-angle
  old: 'rotate: {axis: [1, 0, 0], angle: 90}'
  new: 'rotate: {axis: [1, 0, 0]}'
  field: phases[2].cooperation.vias[1].rotate
  message: rotate must be {axis
  line: 'rotate:'
- id: rotate-angle-nan
  old: 'rotate: {axis: [1, 0, 0], angle: 90}'
  new: 'rotate: {axis: [1, 0, 0], angle: .nan}'
  field: phases[2].cooperation.vias[1].rotate.angle
  message: non-finite
  line: 'rotate:'
- id: rotate-not-mapping
  old: 'rotate: {axis: [1, 0, 0], angle: 90}'
  new: 'rotate: 90'
  field: phases[2].cooperation.vias[1].rotate
  message: valid dictionary
  line: 'rotate: 90'
- id: translate-two-values
  old: 'translate: [0, 14, 17]'
  new: 'translate: [0, 14]'
  field: phases[2].cooperation.vias[0].translate
  message: expected 3 values
  line: 'translate: [0, 14]'
- id: translate-out-of-range
  old: 'translate: [0, 14, 17]'
  new: 'translate: [0, 14, 1.0e+300]'
  field: phases[2].cooperation.vias[0].translate[2]
  message: out of range
  line: 'translate:'
- id: via-duration-zero
  old: "timing: {T1: 0.75, T2: 2.25, Tf: 3.0}\n        - name: turned"
  new: "duration: 0\n        - name: turned"
  field: phases[2].cooperation.vias[0].duration
  message: must be positive
  line: 'duration: 0'
- id: via-duration-and-timing
  old: '          timing: {T1: 0.75, T2: 2.25, Tf: 3.0}

    '
  new: "          timing: {T1: 0.75, T2: 2.25, Tf: 3.0}\n          duration: 3\n"
  field: phases[2].cooperation.vias[0]
  message: give either duration or timing
  line: '- name: lifted'
- id: via-timing-Tf-zero
  old: '{T1: 0.75, T2: 2.25, Tf: 3.0}'
  new: '{T1: 0, T2: 0, Tf: 0}'
  field: phases[2].cooperation.vias[0].timing.Tf
  message: Tf must be positive
  line: 'timing: {T1: 0,'
- id: via-timing-missing-T2
  old: '{T1: 0.75, T2: 2.25, Tf: 3.0}'
  new: '{T1: 0.75, Tf: 3.0}'
  field: phases[2].cooperation.vias[0].timing.T2
  message: missing required field
  line: 'timing: {T1: 0.75, Tf'
- id: via-speed-limit-negative
  old: '{T1: 0.75, T2: 2.25, Tf: 3.0}'
  new: '{v_max: -1, a_max: 1}'
  field: phases[2].cooperation.vias[0].timing.v_max
  message: must be positive
  line: 'timing: {v_max'
- id: via-timing-unknown-key
  old: '{T1: 0.75, T2: 2.25, Tf: 3.0}'
  new: '{T1: 0.75, T2: 2.25, Tf: 3.0, T4: 1}'
  field: phases[2].cooperation.vias[0].timing.T4
  message: unknown field
  line: 'timing: {T1: 0.75, T2: 2.25, Tf: 3.0, T4'
- id: blend-time-negative
  old: 'mode: stop'
  new: "mode: blend\n      blend_time: -1"
  field: phases[2].cooperation.blend_time
  message: must be positive
  line: 'blend_time: -1'
- id: key-not-text
  old: 'rate: 20

    '
  new: 'rate: 20

    ? [a]: 1

    '
  field: null
  message: a key must be text
  line: '? [a]: 1'
- id: key-boolean
  old: 'rate: 20

    '
  new: 'rate: 20

    on: 1

    '
  field: null
  message: yes/no/on/off
  line: 'on: 1'
- id: recursive-alias
  old: 'rate: 20

    '
  new: 'rate: 20

    x: &a [*a]

    '
  field: null
  message: recursive alias
  line: 'x: &a'
- id: deep-nesting
  old: 'rate: 20

    '
  new: 'rate: 20

    x: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]

    '
  field: null
  message: nest
  line: 'x: [[['
- id: huge-integer
  old: 'mass: 0.5'
  new: 'mass: 9999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999'
  field: null
  message: integer of 400 characters is out of range
  line: 'mass: 999'
- id: value-not-readable
  old: 'mass: 0.5'
  new: 'mass: !!float abc'
  field: null
  message: cannot read the value
  line: 'mass: !!float'
- id: max-accel-not-positive
  old: "      home: [90, -60, 60, 0, 0]\n"
  new: "      home: [90, -60, 60, 0, 0]\n      max_accel: [180, 180, 0, 180, 180]\n"
  field: workcell.robots[0].max_accel[2]
  message: "must be positive, got 0"
  line: "max_accel:"
- id: max-accel-wrong-count
  old: "      home: [90, -60, 60, 0, 0]\n"
  new: "      home: [90, -60, 60, 0, 0]\n      max_accel: [180, 180]\n"
  field: workcell.robots[0].max_accel
  message: "expected one number or 5 values (the model 'Rhino XR-3' has 5 joints), got 2 values"
  line: "max_accel:"
- id: blend-radius-stop-mode
  old: "      mode: stop\n"
  new: "      mode: stop\n      blend_radius: 1.0\n"
  field: phases[2].cooperation.blend_radius
  message: "blend_radius needs mode: blend (mode is stop)"
  line: "blend_radius:"
- id: blend-radius-too-large
  old: "      mode: stop\n"
  new: "      mode: blend\n      blend_radius: 15.0\n"
  field: phases[2].cooperation.blend_radius
  message: "blend_radius 15 cm is more than half of segment 0 ('lifted')"
  line: "blend_radius:"
- id: rotate-too-many-turns
  old: "angle: 90"
  new: "angle: 4000"
  field: phases[2].cooperation.vias[1].rotate.angle
  message: "more than ten full turns"
  line: "angle: 4000"
- id: orthonormalize-not-a-boolean
  old: "rate: 20\n"
  new: "rate: 20\northonormalize: maybe\n"
  field: orthonormalize
  message: "boolean"
  line: "orthonormalize:"
