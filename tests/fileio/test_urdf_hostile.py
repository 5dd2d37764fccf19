"""Hostile URDF files and meshes: the file itself a FIFO or a device, entities (billion
laughs, external files), deep nesting, special files named as meshes. Each one is a
one-line InputError naming the file (and the line where there is one), in bounded time,
or loads with the link's fallback capsule and a warning."""

import os
import warnings
from pathlib import Path

import numpy as np
import pytest

from coopsim.errors import InputError
from coopsim.fileio.model_file import load_model
from coopsim.fileio.task_file import load_task_text

ROOT = Path(__file__).resolve().parents[2]
SMALL = (ROOT / "fuzz/corpus/small_arm.urdf").read_text()
CUBE = "\n".join(["solid c"] + [
    f"facet normal 0 0 0\n outer loop\n  vertex {a}\n  vertex {b}\n  vertex {c}\n endloop\n"
    "endfacet" for a, b, c in [
        ("0 0 0", "0 1 0", "1 1 0"), ("0 0 0", "1 1 0", "1 0 0"), ("0 0 1", "1 0 1", "1 1 1"),
        ("0 0 1", "1 1 1", "0 1 1"), ("0 0 0", "1 0 0", "1 0 1"), ("0 0 0", "1 0 1", "0 0 1"),
        ("0 1 0", "1 1 1", "1 1 0"), ("0 1 0", "0 1 1", "1 1 1"), ("0 0 0", "0 0 1", "0 1 1"),
        ("0 0 0", "0 1 1", "0 1 0"), ("1 0 0", "1 1 0", "1 1 1"), ("1 0 0", "1 1 1", "1 0 1")]]
    + ["endsolid c", ""])


def one_line(exc: InputError) -> str:
    msg = str(exc)
    assert "\n" not in msg and msg.isprintable()
    return msg


def write_arm(tmp_path, text=SMALL, name="arm.urdf"):
    (tmp_path / "cube.stl").write_text(CUBE)
    p = tmp_path / name
    p.write_text(text)
    return p


def test_the_seed_arm_loads(tmp_path):
    m = load_model(write_arm(tmp_path))
    assert m.joint_names == ("j1", "j2", "j3")


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs")
def test_a_urdf_that_is_a_fifo_or_a_device_is_refused_without_reading(tmp_path):
    fifo = tmp_path / "arm.urdf"
    os.mkfifo(fifo)
    with pytest.raises(InputError) as ei:      # used to block forever in the read
        load_model(fifo)
    assert "FIFO" in one_line(ei.value) and str(fifo) in str(ei.value)
    zero = tmp_path / "zero.urdf"
    zero.symlink_to("/dev/zero")
    with pytest.raises(InputError) as ei:      # used to read until memory ran out
        load_model(zero)
    assert "character device" in one_line(ei.value)
    (tmp_path / "dir.urdf").mkdir()
    with pytest.raises(InputError, match="directory"):
        load_model(tmp_path / "dir.urdf")


def test_a_urdf_robot_entry_naming_a_fifo_names_the_task_line(tmp_path):
    os.mkfifo(tmp_path / "arm.urdf")
    text = (ROOT / "tests/data/two_rhinos.yaml").read_text().replace(
        "model: rhino_xr3", "model: arm.urdf", 1)
    with pytest.raises(InputError) as ei:
        load_task_text(text, "t.yaml", base_dir=tmp_path)
    msg = one_line(ei.value)
    assert "FIFO" in msg and "arm.urdf" in msg


def test_a_urdf_over_the_size_limit_is_refused_before_reading(tmp_path, monkeypatch):
    import coopsim.fileio.urdf as urdf
    monkeypatch.setattr(urdf, "MAX_URDF_BYTES", 1000)
    with pytest.raises(InputError, match="more than the limit of 1000 bytes"):
        load_model(write_arm(tmp_path))


def test_a_urdf_that_is_not_utf8_names_the_line(tmp_path):
    p = tmp_path / "arm.urdf"
    p.write_bytes(SMALL.encode().replace(b"small_arm", b"sm\xffall", 1))
    with pytest.raises(InputError) as ei:
        load_model(p)
    assert "0xff" in one_line(ei.value) and ei.value.line == SMALL.split(
        "\n").index('<robot name="small_arm">') + 1


LAUGHS = ('<!DOCTYPE robot [<!ENTITY a "aaaaaaaaaa">' + "".join(
    f'<!ENTITY {n} "{("&" + p + ";") * 10}">' for p, n in zip("abcdefg", "bcdefgh")) + "]>")


@pytest.mark.parametrize("prologue, use", [
    (LAUGHS, "&h;"),                                          # 10^8 characters if expanded
    ('<!DOCTYPE robot [<!ENTITY x SYSTEM "file:///dev/zero">]>', "&x;"),
    ('<!DOCTYPE robot [<!ENTITY x SYSTEM "file:///etc/passwd">]>', "&x;"),
    ('<!DOCTYPE robot [<!ENTITY % p SYSTEM "file:///dev/zero"> %p;]>', ""),
])
def test_entities_are_never_expanded(tmp_path, prologue, use):
    text = SMALL.replace('<?xml version="1.0"?>', prologue).replace(
        'name="small_arm"', f'name="small_arm{use}"')
    with pytest.raises(InputError) as ei:      # refused, never expanded or read
        load_model(write_arm(tmp_path, text))
    assert "arm.urdf:" in one_line(ei.value)


@pytest.mark.parametrize("prologue", [
    '<!DOCTYPE robot SYSTEM "fifo">',           # an external DTD (a FIFO: reading it blocks)
    '<!DOCTYPE robot [<!ENTITY % p SYSTEM "fifo"> %p;]>',
    '<!DOCTYPE robot [<!ENTITY x SYSTEM "fifo">]>',
    '<!DOCTYPE robot>',
])
def test_any_doctype_is_refused_at_its_line(tmp_path, prologue):
    os.mkfifo(tmp_path / "fifo")
    text = SMALL.replace('<?xml version="1.0"?>', '<?xml version="1.0"?>\n<!-- x -->\n'
                         + prologue).replace('<link name="tool"/>',
                                             '<link name="tool">&x;</link>' if "x SYSTEM" in
                                             prologue else '<link name="tool"/>')
    with pytest.raises(InputError) as ei:
        load_model(write_arm(tmp_path, text))
    assert "DOCTYPE" in one_line(ei.value) and ei.value.line == 3


def _line_of(text, needle):
    return text[:text.index(needle)].count("\n") + 1


J1_ORIGIN = '<origin xyz="0 0 0.1" rpy="0 0 0"/>'
L1_INERTIA = 'ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.005"'


@pytest.mark.parametrize("old, new, field, words", [
    (J1_ORIGIN, '<origin xyz="nan 0 0.1" rpy="0 0 0"/>', "joint 'j1'", "finite"),
    (J1_ORIGIN, '<origin xyz="inf 0 0.1" rpy="0 0 0"/>', "joint 'j1'", "finite"),
    (J1_ORIGIN, '<origin xyz="1e308 0 0.1" rpy="0 0 0"/>', "joint 'j1'", "out of range"),
    (J1_ORIGIN, '<origin xyz="0 0 0.1" rpy="0 1e400 0"/>', "joint 'j1'", "finite"),
    (J1_ORIGIN, '<origin xyz="' + "9" * 400 + ' 0 0"/>', "joint 'j1'", "finite"),
    ('<mass value="1.5"/>', '<mass value="-1.5"/>', "link 'l1'", "negative mass"),
    ('<mass value="1.5"/>', '<mass value="nan"/>', "link 'l1'", "finite"),
    (L1_INERTIA, L1_INERTIA.replace('ixx="0.02"', 'ixx="-0.02"'), "link 'l1'",
     "positive semi-definite"),
    ('lower="-2" upper="2"', 'lower="2" upper="-2"', "joint 'j2'", "inverted"),
    ('lower="-2" upper="2"', 'lower="1" upper="1"', "joint 'j2'", "inverted or empty"),
    ('<axis xyz="0 1 0"/>', '<axis xyz="nan 1 0"/>', "joint 'j2'", "finite"),
    ('<axis xyz="0 1 0"/>', '<axis xyz="0 0 0"/>', "joint 'j2'", "axis is zero"),
    ('<axis xyz="0 1 0"/>', '<axis xyz="1e-300 0 0"/>', "joint 'j2'", "axis is zero"),
    ('<parent link="base_link"/><child link="l1"/>', '<parent link="tool"/><child link="l1"/>',
     "link 'l1'", "loop"),
    ('</robot>', '<joint name="jx" type="fixed"><parent link="base_link"/>'
     '<child link="l2"/></joint></robot>', "joint 'jx'", "two parent joints"),
    ('<child link="l1"/>', '<child link="nope"/>', "joint 'j1'", "not defined"),
    ('scale="0.2 0.05 0.05"', 'scale="0.2 0 0.05"', "link 'l2'", "zero factor"),
    ('name="j2"', 'name="' + "j" * 5000 + '"', "joint 'jjj", "5000 characters"),
    ('name="j2"', 'name="j\u0085"', "joint 'j", "control characters"),
    ('name="j2"', 'name="j.2"', "joint 'j.2'", "must not contain '.'"),
    ('<link name="l2">', '<link name="' + "L" * 300 + '">', "link 'LLL", "300 characters"),
])
def test_bad_values_name_the_file_line_and_element(tmp_path, old, new, field, words):
    assert old in SMALL
    text = SMALL.replace(old, new, 1)
    if old.startswith('<link name="l2">'):
        text = text.replace('link="l2"', 'link="' + "L" * 300 + '"')
    with pytest.raises(InputError) as ei:
        load_model(write_arm(tmp_path, text))
    msg = one_line(ei.value)
    # the line of the element itself (or of its joint / link, for the graph's errors)
    expect = {_line_of(text, new.split(">")[0][:60])}
    if "loop" in words:
        expect = {_line_of(text, '<link name="l1">')}
    if "not defined" in words:
        expect = {_line_of(text, new)}
    assert ei.value.line in expect, msg
    assert f"arm.urdf:{ei.value.line}: {field}" in msg and words in msg, msg


def test_a_chain_of_more_than_64_moving_joints_is_refused_before_it_is_built(tmp_path):
    chain = "".join(
        f'<link name="c{i}"/><joint name="cj{i}" type="revolute"><parent '
        f'link="{"tool" if i == 0 else f"c{i - 1}"}"/><child link="c{i}"/>'
        f'<limit lower="-1" upper="1" velocity="1" effort="1"/></joint>\n'
        for i in range(10_000))
    text = SMALL.replace("</robot>", chain + "</robot>")
    with pytest.raises(InputError) as ei:
        load_model(write_arm(tmp_path, text))
    # joints j1, j2, j3 and cj0 .. cj60 are 64: cj61 is the first one too many
    assert "10003 moving joints, more than 64" in one_line(ei.value)
    assert ei.value.line == _line_of(text, '<joint name="cj61"')
    m = load_model(write_arm(tmp_path, SMALL.replace("</robot>", "".join(
        chain.split("\n")[:61]) + "</robot>")))
    assert len(m.joint_names) == 64


def test_inertia_no_body_has_warns_with_its_line_and_is_kept(tmp_path):
    text = SMALL.replace(L1_INERTIA, 'ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.5"')
    with pytest.warns(UserWarning, match=r"arm\.urdf:%d: link 'l1': inertia violates the "
                      r"triangle inequality" % _line_of(text, 'izz="0.5"')):
        m = load_model(write_arm(tmp_path, text))
    # the file's numbers (turned into the kernel frame: the same principal moments)
    assert np.linalg.eigvalsh(m.link_inertia[0]) == pytest.approx([0.01, 0.01, 0.5])
    text = SMALL.replace('<mass value="1.5"/>', '<mass value="0"/>')
    with pytest.warns(UserWarning, match="mass 0 kg with a non-zero inertia"):
        load_model(write_arm(tmp_path, text))
    with warnings.catch_warnings():                            # a flat body is a body
        warnings.simplefilter("error")
        load_model(write_arm(tmp_path, SMALL.replace(
            L1_INERTIA, 'ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.02"')))


def test_check_on_a_task_with_a_hostile_urdf_exits_2_with_one_line(tmp_path):
    import contextlib
    import io
    from coopsim.cli.main import main
    task = (ROOT / "tests/data/two_rhinos.yaml").read_text().replace(
        "model: rhino_xr3", "model: arm.urdf", 1)
    (tmp_path / "t.yaml").write_text(task)
    for text in (SMALL.replace('<mass value="1.5"/>', '<mass value="nan"/>'),
                 '<!DOCTYPE r [<!ENTITY x SYSTEM "file:///etc/passwd">]>\n'
                 + SMALL.split("\n", 1)[1].replace('name="small_arm"', 'name="&x;"'),
                 SMALL.replace('<axis xyz="0 1 0"/>', '<axis xyz="0 0 0"/>')):
        write_arm(tmp_path, text)
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            rc = main(["check", str(tmp_path / "t.yaml")])
        lines = err.getvalue().strip().splitlines()
        assert rc == 2 and len(lines) == 1 and "arm.urdf:" in lines[0], err.getvalue()
        assert "root:" not in err.getvalue() + out.getvalue()


def test_deep_nesting_is_an_error_or_ignored_in_bounded_time(tmp_path):
    text = SMALL.replace("</robot>", "<a>" * 20000 + "</a>" * 20000 + "</robot>")
    try:
        load_model(write_arm(tmp_path, text))
    except InputError as exc:
        assert "arm.urdf:" in one_line(exc)


@pytest.mark.parametrize("target", ["/dev/zero", "fifo", "missing.stl", "folder"])
def test_special_files_as_meshes_warn_and_fall_back(tmp_path, target):
    os.mkfifo(tmp_path / "fifo")
    (tmp_path / "folder").mkdir()
    text = SMALL.replace('filename="cube.stl" scale="0.2 0.05 0.05"', f'filename="{target}"')
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        m = load_model(write_arm(tmp_path, text))
    assert m.joint_names == ("j1", "j2", "j3")
    msg = next(str(x.message) for x in w if target in str(x.message))
    assert ("not found" if target == "missing.stl" else "not a regular file") in msg
