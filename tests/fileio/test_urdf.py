"""URDF files in: defaults for the chain's ends, limits, inertial data, xacro, task files
and `coopsim info`; bad files give one line naming the file, the line and the element."""

import contextlib
import io
import textwrap

import numpy as np
import pytest

from coopsim.cli.main import EXIT_BAD_INPUT, EXIT_OK, main
from coopsim.errors import InputError
from coopsim.fileio.urdf import CONTINUOUS_LIMIT, load_urdf
from coopsim.fileio.urdf_write import model_urdf
from coopsim.robots import forward_kinematics, load_model

ARM = textwrap.dedent("""\
    <?xml version="1.0"?>
    <robot name="two_link">
      <link name="world"/>
      <link name="base">
        <inertial><origin xyz="0 0 0.05"/><mass value="2"/>
          <inertia ixx="0.01" iyy="0.01" izz="0.02"/></inertial>
      </link>
      <link name="upper">
        <inertial><origin xyz="0.2 0 0" rpy="0 0 1.5707963267948966"/><mass value="3"/>
          <inertia ixx="0.01" iyy="0.05" izz="0.06" ixy="0.001"/></inertial>
        <collision><geometry><cylinder radius="0.06" length="0.4"/></geometry></collision>
      </link>
      <link name="flange"><inertial><mass value="0.5"/>
          <inertia ixx="0.001" iyy="0.001" izz="0.001"/></inertial></link>
      <link name="fore"/>
      <link name="tool0"/>
      <joint name="mount" type="fixed"><parent link="world"/><child link="base"/>
        <origin xyz="0 0 0.1"/></joint>
      <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
        <origin xyz="0 0 0.2" rpy="1.5707963267948966 0 0"/><axis xyz="0 1 0"/>
        <limit lower="-1" upper="2" velocity="3" effort="40"/></joint>
      <joint name="flange_fix" type="fixed"><parent link="upper"/><child link="flange"/>
        <origin xyz="0.4 0 0"/></joint>
      <joint name="elbow" type="continuous"><parent link="flange"/><child link="fore"/>
        <axis xyz="0 0 -1"/><limit velocity="0" effort="0"/></joint>
      <joint name="slide" type="prismatic"><parent link="fore"/><child link="tool0"/>
        <origin xyz="0.3 0 0"/><axis xyz="1 0 0"/>
        <limit lower="0" upper="0.1" velocity="0.5" effort="200"/></joint>
    </robot>
    """)


def write(tmp_path, text, name="arm.urdf"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_defaults_limits_and_inertial(tmp_path):
    m = load_urdf(write(tmp_path, ARM))
    assert m.joint_names == ("shoulder", "elbow", "slide")
    assert m.joint_types == ("revolute", "revolute", "prismatic")
    assert m.link_names == ("world", "upper", "fore", "tool0")
    np.testing.assert_allclose(m.q_min, [-1, -CONTINUOUS_LIMIT, 0])
    np.testing.assert_allclose(m.q_max, [2, CONTINUOUS_LIMIT, 0.1])
    np.testing.assert_allclose(m.qd_max, [3, np.inf, 0.5])       # velocity 0: not given
    np.testing.assert_allclose(m.tau_max, [40, np.inf, 200])
    # link 1 = upper + flange (fixed to it); the base's mass is not an arm link
    assert m.link_mass[0] == pytest.approx(3.5)
    assert m.link_mass[1] == 0 and m.link_mass[2] == 0
    # the capsule fitted to its 6 cm cylinder (rims as circumscribed 180-gons: 0.015 % wider)
    assert m.link_radius[0] == pytest.approx(0.06, rel=2e-4)
    # the merged com, by hand, in upper's frame: (3 * 0.2 + 0.5 * 0.4) / 3.5 along x
    com_upper = (m.X_link[0] @ np.array([0.8 / 3.5, 0, 0, 1]))[:3]    # in kernel frame 1
    np.testing.assert_allclose(m.link_com[0], com_upper, atol=1e-15)
    # FK by hand at q = (0, 0, 0.05): base at z 0.3 (0.1 + 0.2), turned +90 deg about x
    X = forward_kinematics(m, [0.0, 0.0, 0.05])[0]
    np.testing.assert_allclose(X[:3, 3], [0.4 + 0.3 + 0.05, 0, 0.3], atol=1e-15)
    # shoulder +90 deg about its y axis, which the roll of +90 deg about x turns onto z
    X = forward_kinematics(m, [np.pi / 2, 0.0, 0.0])[0]
    np.testing.assert_allclose(X[:3, 3], [0, 0.7, 0.3], atol=1e-12)


def test_inertia_of_merged_links_by_parallel_axes(tmp_path):
    m = load_urdf(write(tmp_path, ARM))
    # in upper's frame: upper's inertia turned 90 deg about z, plus flange's, plus m d^2
    Rz = np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1.0]])
    I_u = Rz @ np.array([[0.01, 0.001, 0], [0.001, 0.05, 0], [0, 0, 0.06]]) @ Rz.T
    c = 0.8 / 3.5
    shift = lambda mass, x: mass * (x * x) * np.diag([0, 1, 1])  # noqa: E731
    I = I_u + shift(3, 0.2 - c) + np.eye(3) * 0.001 + shift(0.5, 0.4 - c)
    A = m.X_link[0][:3, :3]
    np.testing.assert_allclose(m.link_inertia[0], A @ I @ A.T, atol=1e-15)


def test_base_and_tip_links(tmp_path):
    p = write(tmp_path, ARM)
    m = load_urdf(p, base_link="upper", tip_link="fore")
    assert m.joint_names == ("elbow",)
    full = load_urdf(p)
    sub = load_urdf(p, base_link="base", tip_link="fore")
    q = np.array([[0.3, -0.7, 0.0]])
    X_full = forward_kinematics(full, q)[0]
    # base link 'base' sits at z 0.1 in 'world'; the sub-chain ends before the slider
    X_sub = forward_kinematics(sub, q[:, :2])[0]
    off = np.eye(4)
    off[2, 3] = 0.1
    slide = np.eye(4)
    slide[0, 3] = 0.3
    np.testing.assert_allclose(off @ X_sub @ slide, X_full, atol=1e-15)


BAD = {
    "malformed": (ARM.replace("</robot>", "</robt>"), "malformed XML"),
    "missing_link": (ARM.replace('<child link="fore"/>', '<child link="forearm"/>'),
                     "child link 'forearm' is not defined"),
    "loop": (ARM.replace("</robot>", '<joint name="back" type="fixed"><parent link="tool0"/>'
                         '<child link="upper"/></joint></robot>'), "loop"),
    "negative_mass": (ARM.replace('<mass value="3"/>', '<mass value="-3"/>'), "negative mass"),
    "inverted": (ARM.replace('lower="-1" upper="2"', 'lower="2" upper="-1"'),
                 "limits inverted"),
    "branch": (ARM.replace("</robot>", '<link name="cam"/><joint name="camj" type="fixed">'
                           '<parent link="upper"/><child link="cam"/></joint></robot>'),
               "give tip_link"),
    "mimic": (ARM.replace('<axis xyz="0 0 -1"/>', '<axis xyz="0 0 -1"/><mimic joint="shoulder"/>'),
              "mimic"),
    "floating": (ARM.replace('name="elbow" type="continuous"', 'name="elbow" type="floating"'),
                 "floating"),
    "no_limit": (ARM.replace('<limit lower="-1" upper="2" velocity="3" effort="40"/>', ''),
                 "needs <limit"),
    "bad_number": (ARM.replace('xyz="0.4 0 0"', 'xyz="0.4 zero 0"'), "not numbers"),
    "zero_axis": (ARM.replace('<axis xyz="0 1 0"/>', '<axis xyz="0 0 0"/>'), "axis is zero"),
    "not_psd": (ARM.replace('izz="0.06" ixy="0.001"', 'izz="-0.06"'), "positive semi-definite"),
    "not_robot": ('<?xml version="1.0"?>\n<model name="x"/>\n', "not <robot>"),
    # numbers beyond the task files' bound (1e12) would overflow in the inertia moves
    "huge_inertial_origin": (ARM.replace('<origin xyz="0.2 0 0"', '<origin xyz="1e300 0 0"'),
                             "1e+300 out of range"),
    "huge_joint_origin": (ARM.replace('<origin xyz="0 0 0.2"', '<origin xyz="0 0 1e200"'),
                          "1e+200 out of range"),
    "huge_axis": (ARM.replace('<axis xyz="0 1 0"/>', '<axis xyz="0 1e13 0"/>'),
                  "out of range"),
    "huge_limit": (ARM.replace('upper="2" velocity="3"', 'upper="2e15" velocity="3"'),
                   "out of range"),
    "huge_velocity": (ARM.replace('velocity="3"', 'velocity="1e20"'), "out of range"),
    "huge_mass": (ARM.replace('<mass value="3"/>', '<mass value="1e13"/>'), "out of range"),
    "huge_inertia": (ARM.replace('ixx="0.01" iyy="0.05"', 'ixx="1e250" iyy="0.05"'),
                     "out of range"),
    "huge_damping": (ARM.replace('<axis xyz="0 1 0"/>',
                                 '<axis xyz="0 1 0"/><dynamics damping="1e300"/>'),
                     "out of range"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_urdf_one_line_naming_file_line_element(tmp_path, case):
    text, what = BAD[case]
    p = write(tmp_path, text, f"{case}.urdf")
    with pytest.raises(InputError) as ei:
        load_urdf(p)
    msg = str(ei.value)
    assert "\n" not in msg and what in msg and str(p) in msg
    assert ei.value.line is not None
    # the line named is inside the element named: its opening tag is on or before it
    el = ei.value.field or ""
    if el.startswith(("link ", "joint ")):
        kind, name = el.split(" ", 1)
        opening = f'<{kind} name="{name.strip(chr(39))}"'
        assert opening in "\n".join(text.splitlines()[:ei.value.line])
    # the command line: one line on stderr, exit 2
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(["info", str(p)])
    assert rc == EXIT_BAD_INPUT
    assert what in err.getvalue() and len(err.getvalue().strip().splitlines()) == 1


def test_branch_is_fine_with_tip_link(tmp_path):
    text = BAD["branch"][0]
    m = load_urdf(write(tmp_path, text), tip_link="tool0")
    assert m.n == 3


def test_info_prints_the_chain(tmp_path):
    p = write(tmp_path, ARM)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        rc = main(["info", str(p), "--tip-link", "fore"])
    assert rc == EXIT_OK
    text = out.getvalue()
    assert "kinematic chain" in text and "shoulder" in text and "slide" not in text


def test_xacro_expands(tmp_path):
    pytest.importorskip("xacrodoc")
    text = ARM.replace('<robot name="two_link">',
                       '<robot name="two_link" xmlns:xacro="http://www.ros.org/wiki/xacro">'
                       '<xacro:property name="upper_len" value="0.4"/>')
    text = text.replace('<origin xyz="0.4 0 0"/>', '<origin xyz="${upper_len} 0 0"/>')
    m = load_model(write(tmp_path, text, "arm.urdf.xacro"))
    ref = load_urdf(write(tmp_path, ARM))
    q = np.array([[0.3, 0.2, 0.05]])
    np.testing.assert_allclose(forward_kinematics(m, q), forward_kinematics(ref, q), atol=1e-15)


@pytest.mark.parametrize("task, model", [("two_rhinos.yaml", "rhino_xr3"),
                                         ("puma_slider_task.yaml", "puma560")])
def test_task_file_with_a_urdf_model_plans(tmp_path, task, model):
    """A task file naming a URDF (relative to the task file) plans like the DH model:
    same feasibility, same tool path; the PUMA (numerical IK for both) the same joints."""
    from coopsim.fileio.task_file import load_task
    from coopsim.planning.planner import plan_task
    from pathlib import Path
    data = Path(__file__).resolve().parent.parent / "data" / task
    (tmp_path / "models").mkdir()
    (tmp_path / "models" / "arm.urdf").write_text(model_urdf(load_model(model)))
    text = data.read_text()
    assert f"model: {model}" in text
    task_u = tmp_path / "task.yaml"
    task_u.write_text(text.replace(f"model: {model}", "model: models/arm.urdf"))
    task_d = tmp_path / "task_dh.yaml"
    task_d.write_text(text)
    pu, pd = plan_task(load_task(task_u)), plan_task(load_task(task_d))
    assert pu.robots[0].q.shape == pd.robots[0].q.shape
    assert pu.feasible == pd.feasible
    for ru, rd in zip(pu.robots, pd.robots):
        np.testing.assert_allclose(ru.X_BT[:, :3, 3], rd.X_BT[:, :3, 3], atol=1e-6)
        if model == "puma560":
            np.testing.assert_allclose(ru.q, rd.q, atol=1e-7)


def test_written_urdf_keeps_every_link_radius(tmp_path):
    """The DH -> URDF writer gives a zero-length link (PUMA: joints 1-2 and 4-6 meet) a
    sphere of its radius, so the collision radii read back equal the model's."""
    from coopsim.fileio.urdf import load_urdf as _load
    from coopsim.fileio.urdf_write import model_urdf as _write
    from coopsim.robots import load_model as _model
    for name in ("puma560", "rhino_xr3"):
        m = _model(name)
        p = tmp_path / f"{name}.urdf"
        p.write_text(_write(m))
        assert "<sphere" in p.read_text() or name == "rhino_xr3"
        back = _load(p).link_radius
        # links read back get the least-volume capsule around their written shape: a
        # sphere or a long cylinder gives the model's radius exactly; a short fat
        # cylinder (the Rhino's 9.5 mm link 4 of radius 30 mm) is enclosed more tightly
        # by a ball whose radius is the cylinder's half diagonal (its rim polygons are
        # circumscribed: 1 / cos(pi / CYLINDER_SIDES) wider)
        from coopsim.interference.fit import CYLINDER_SIDES
        L = np.hypot(m.a, m.d)
        half_diag = np.hypot(m.link_radius, 0.5 * L) / np.cos(np.pi / CYLINDER_SIDES)
        disc = L < m.link_radius
        np.testing.assert_allclose(back[~disc], m.link_radius[~disc], atol=1e-12)
        assert np.all((back[disc] >= m.link_radius[disc] - 1e-12)
                      & (back[disc] <= half_diag[disc] + 1e-12))
