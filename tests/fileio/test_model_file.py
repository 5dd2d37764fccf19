"""Robot model files: the shipped models load in SI, bad files name file, field and line."""

import textwrap

import numpy as np
import pytest

from coopsim.errors import InputError
from coopsim.fileio.model_file import builtin_models, load_model

GOOD = """\
name: two link
units: {length: cm, angle: deg, mass: g}
joints:
  - name: j1
    dh: {theta: 0, d: 10, a: 20, alpha: 90}
    limits: {min: -90, max: 90}
    link: {mass: 500, com: [1, 2, 3], inertia: [1, 2, 3, 0, 0, 0], radius: 2}
  - name: j2
    dh: {a: 15, alpha: 0, d: 0, theta: 0}
    limits: {min: -120, max: 120}
    max_speed: 45
"""


def write(tmp_path, text, name="arm.yaml"):
    p = tmp_path / name
    p.write_text(textwrap.dedent(text))
    return p


def test_shipped_models_load_in_si():
    assert {"rhino_xr3", "puma560"} <= set(builtin_models())
    rhino = load_model("rhino_xr3")
    assert rhino.n == 5 and rhino.units.length == "cm"
    assert rhino.d[0] == pytest.approx(0.2604)
    assert rhino.alpha[0] == pytest.approx(-np.pi / 2)
    np.testing.assert_allclose(rhino.a, [0, 0.2286, 0.2286, 0.0095, 0])
    assert rhino.link_inertia[0, 0, 0] == pytest.approx(69.0e-4)     # kg cm^2 -> kg m^2
    assert rhino.qd_max[0] == pytest.approx(np.radians(60))
    puma = load_model("puma560")
    assert puma.n == 6 and puma.a[1] == pytest.approx(0.4318)
    assert puma.q_min[1] == pytest.approx(np.radians(-45))


def test_small_file_converted(tmp_path):
    m = load_model(write(tmp_path, GOOD))
    np.testing.assert_allclose(m.d, [0.10, 0.0])
    np.testing.assert_allclose(m.a, [0.20, 0.15])
    np.testing.assert_allclose(m.alpha, [np.pi / 2, 0.0])
    assert m.link_mass[0] == pytest.approx(0.5)
    np.testing.assert_allclose(m.link_com[0], [0.01, 0.02, 0.03])
    np.testing.assert_allclose(np.diag(m.link_inertia[0]), np.array([1, 2, 3]) * 1e-3 * 1e-4)
    assert m.qd_max[1] == pytest.approx(np.radians(45)) and m.qd_max[0] == np.inf


@pytest.mark.parametrize("old, new, pattern", [
    ("  - name: j1\n", "  - name: j1\n    colour: red\n",
     r"arm\.yaml:5: joints\[0\]\.colour: unknown field"),
    ("    limits: {min: -90, max: 90}\n", "",
     r"arm\.yaml:4: joints\[0\]\.limits: missing required field"),
    ("name: two link\n", "",
     r"arm\.yaml:1: name: missing required field"),
    ("limits: {min: -120, max: 120}", "limits: {min: 120, max: 120}",
     r"arm\.yaml:10: joints\[1\]\.limits: limits\.min \(120\.0\) must be below limits\.max"),
    ("mass: 500", "mass: -5",
     r"arm\.yaml:7: joints\[0\]\.link\.mass: mass must not be negative, got -5"),
    ("inertia: [1, 2, 3, 0, 0, 0]", "inertia: [1, 1, 1, 5, 0, 0]",
     r"arm\.yaml:7: joints\[0\]\.link\.inertia: inertia tensor is not positive semi-definite"),
    ("units: {length: cm", "units: {length: furlong",
     r"arm\.yaml:\d+: units\.length: unknown length unit 'furlong'"),
    ("max_speed: 45", "max_speed: -1",
     r"arm\.yaml:11: joints\[1\]\.max_speed: max_speed must be a positive number"),
    # values accepted before and wrong: NaN torques, drives.csv full of nan, "Feasible"
    ("    max_speed: 45\n", "    max_speed: 45\n    drive: {gear_ratio: .inf}\n",
     r"arm\.yaml:12: joints\[1\]\.drive\.gear_ratio: non-finite number inf"),
    ("    max_speed: 45\n", "    max_speed: 45\n    drive: {motor_inertia: .nan}\n",
     r"arm\.yaml:12: joints\[1\]\.drive\.motor_inertia: non-finite number nan"),
    ("    max_speed: 45\n", "    max_speed: 45\n    drive: {viscous_friction: -0.1}\n",
     r"arm\.yaml:12: joints\[1\]\.drive\.viscous_friction: viscous_friction must not be "
     r"negative"),
    ("    max_speed: 45\n", "    max_speed: 45\n    drive: {coulomb_friction: -1}\n",
     r"arm\.yaml:12: joints\[1\]\.drive\.coulomb_friction: coulomb_friction must not be"),
    ("    max_speed: 45\n", "    max_speed: 45\n    drive: {motor_inertia: -1.0e-6}\n",
     r"arm\.yaml:12: joints\[1\]\.drive\.motor_inertia: motor_inertia must not be"),
    ("    max_speed: 45\n", "    max_speed: 45\n    drive: {gear_ratio: 0}\n",
     r"arm\.yaml:12: joints\[1\]\.drive\.gear_ratio: gear_ratio must be positive"),
    # a zero gear ratio next to a motor torque: the gear ratio is the bad field (it was
    # reported as motor_torque 0.0 on the motor_torque line)
    ("    max_speed: 45\n", "    max_speed: 45\n    drive:\n      motor_torque: 0.02\n"
     "      gear_ratio: 0\n",
     r"/arm\.yaml:14: joints\[1\]\.drive\.gear_ratio: gear_ratio must be positive, got 0"),
    # every DH field is required: a forgotten alpha is not 0
    ("dh: {theta: 0, d: 10, a: 20, alpha: 90}", "dh: {theta: 0, d: 10, a: 20}",
     r"arm\.yaml:5: joints\[0\]\.dh\.alpha: missing required field"),
    ("dh: {a: 15, alpha: 0, d: 0, theta: 0}", "dh: {alpha: 0, d: 0, theta: 0}",
     r"arm\.yaml:9: joints\[1\]\.dh\.a: missing required field"),
    ("dh: {theta: 0, d: 10, a: 20, alpha: 90}", "dh:\n      a: 20\n      alpha: 90\n"
     "      theta: 0",
     r"arm\.yaml:5: joints\[0\]\.dh\.d: missing required field"),
    ("dh: {a: 15, alpha: 0, d: 0, theta: 0}", "dh: {a: 15, alpha: 0, d: 0}",
     r"arm\.yaml:9: joints\[1\]\.dh\.theta: missing required field"),
    ("joints:\n", "tool: {length: .nan}\njoints:\n",
     r"arm\.yaml:3: tool\.length: non-finite number nan"),
    ("joints:\n", "tool: {length: -2}\njoints:\n",
     r"arm\.yaml:3: tool\.length: length must not be negative"),
    ("joints:\n", "tool:\n  radius: -1\njoints:\n",
     r"arm\.yaml:4: tool\.radius: radius must not be negative"),
    ("mass: 500", "mass: true",
     r"arm\.yaml:7: joints\[0\]\.link\.mass: expected a number, got True \(a boolean\)"),
    ("inertia: [1, 2, 3, 0, 0, 0]", "inertia: [1, 1, 100, 0, 0, 0]",
     r"arm\.yaml:7: joints\[0\]\.link\.inertia: principal moments 1, 1, 100 violate the "
     r"triangle inequality"),
    ("inertia: [1, 2, 3, 0, 0, 0]", "inertia: [1, 2, .inf, 0, 0, 0]",
     r"arm\.yaml:7: joints\[0\]\.link\.inertia: .*non-finite"),
    ("dh: {a: 15,", "dh: {a: " + "9" * 400 + ",",
     r"arm\.yaml:9: YAML error: integer of 400 characters is out of range"),
    ("name: two link", "name: \"two\\e[31mlink\"",
     r"arm\.yaml:1: name: a name must not contain control characters, got 'two\\x1b\[31mlink'"),
    ("  - name: j2", "  - name: ''",
     r"arm\.yaml:8: joints\[1\]\.name: a name must not be empty"),
    ("units: {length: cm", "units: {length: [cm]",
     r"arm\.yaml:2: units\.length: unknown length unit \['cm'\]"),
])
def test_bad_model_files(tmp_path, old, new, pattern):
    assert old in GOOD
    with pytest.raises(InputError, match=pattern):
        load_model(write(tmp_path, GOOD.replace(old, new, 1)))


def test_yaml_syntax_error_has_line(tmp_path):
    bad = GOOD.replace("    dh: {a: 15, alpha: 0, d: 0, theta: 0}\n",
                       "    dh: {a: 15, alpha: 0, d: 0, theta: 0\n")
    # the flow mapping opened on line 10 runs into line 11's "limits:"
    with pytest.raises(InputError, match=r"arm\.yaml:1[01]: YAML syntax error: .*expected ','"):
        load_model(write(tmp_path, bad))


def test_error_fields(tmp_path):
    with pytest.raises(InputError) as info:
        load_model(write(tmp_path, GOOD.replace("mass: 500", "mass: -5")))
    assert info.value.field == "joints[0].link.mass" and info.value.line == 7
    assert str(info.value.source).endswith("arm.yaml")


def test_reflection_as_base_is_rejected(tmp_path):
    text = GOOD.replace("joints:\n", "base: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 0]]\njoints:\n")
    with pytest.raises(InputError, match=r"arm\.yaml:3: base: determinant -1\.000: a reflection"):
        load_model(write(tmp_path, text))


def test_unknown_model_and_missing_file(tmp_path):
    with pytest.raises(InputError, match="unknown model 'nope': not a file and not a shipped"):
        load_model("nope")


def test_acceleration_and_drive_torque_limits(tmp_path):
    text = GOOD.replace("    max_speed: 45\n", "    max_speed: 45\n    max_accel: 90\n"
                        "    drive: {gear_ratio: 100, motor_torque: 0.02}\n")
    m = load_model(write(tmp_path, text))
    assert m.qdd_max[1] == pytest.approx(np.radians(90)) and m.qdd_max[0] == np.inf
    assert m.tau_max[1] == pytest.approx(2.0) and m.tau_max[0] == np.inf   # 0.02 N m x 100
    both = text.replace("    max_accel: 90\n", "    max_accel: 90\n    max_torque: 3\n")
    with pytest.raises(InputError, match=r"arm\.yaml:\d+: joints\[1\]\.max_torque: give "
                                         r"max_torque .* or drive\.motor_torque .*not both"):
        load_model(write(tmp_path, both))
    for bad, field in (("max_accel: 90", "max_accel: 0"), ("motor_torque: 0.02",
                                                           "motor_torque: -1")):
        with pytest.raises(InputError, match=r"must be a positive number"):
            load_model(write(tmp_path, text.replace(bad, field)))


def test_shipped_models_carry_documented_limits():
    rhino = load_model("rhino_xr3")
    np.testing.assert_allclose(rhino.qdd_max, np.radians(180.0))
    np.testing.assert_allclose(rhino.tau_max, 0.025 * np.array([262, 524, 524, 524, 384]))
    assert "ASSUMED" in rhino.notes
    puma = load_model("puma560")
    np.testing.assert_allclose(puma.tau_max, [97.6, 186.4, 89.4, 24.2, 20.1, 21.3])
    assert np.all(np.isfinite(puma.qd_max)) and np.all(np.isfinite(puma.qdd_max))
    assert "assumed" in puma.notes.lower()


def test_time_unit_scales_speed_and_acceleration_limits(tmp_path):
    """max_speed is per the file's time unit, max_accel per time unit squared: 45 deg/ms
    is 45000 deg/s, 90 deg/ms^2 is 9e7 deg/s^2 (the same file in s gives 45 deg/s)."""
    text = GOOD.replace("    max_speed: 45\n", "    max_speed: 45\n    max_accel: 90\n")
    in_s = load_model(write(tmp_path, text, "s.yaml"))
    in_ms = load_model(write(tmp_path, text.replace("mass: g}", "mass: g, time: ms}"),
                             "ms.yaml"))
    assert in_ms.units.time == "ms"
    assert in_s.qd_max[1] == pytest.approx(np.radians(45))
    assert in_ms.qd_max[1] == pytest.approx(np.radians(45) * 1e3)
    assert in_ms.qdd_max[1] == pytest.approx(np.radians(90) * 1e6)
    assert in_ms.qd_max[0] == np.inf and in_ms.qdd_max[0] == np.inf
    # lengths, angles, masses and torques do not depend on the time unit
    np.testing.assert_allclose(in_ms.a, in_s.a)
    np.testing.assert_allclose(in_ms.q_max, in_s.q_max)
    np.testing.assert_allclose(in_ms.link_inertia, in_s.link_inertia)


def test_bad_model_file_on_the_command_line(tmp_path):
    """`coopsim info` on a model with a missing DH field: one line, exit 2."""
    import contextlib
    import io

    from coopsim.cli.main import EXIT_BAD_INPUT, main
    p = write(tmp_path, GOOD.replace("a: 20, alpha: 90}", "a: 20}"))
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(["info", str(p)])
    assert rc == EXIT_BAD_INPUT
    lines = err.getvalue().strip().splitlines()
    assert len(lines) == 1 and "arm.yaml:5" in lines[0] and "dh.alpha" in lines[0]
