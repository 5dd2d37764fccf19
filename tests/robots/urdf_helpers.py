"""Random URDF arms written in code, for the chain and URDF tests."""

import numpy as np

from coopsim.robots.chain import matrix_rpy

AXES = ([0, 0, 1], [0, 1, 0], [1, 0, 0], [0, 0, -1], [0, -1, 0], [-1, 0, 0])


def _v(x):
    return " ".join(repr(float(t)) for t in x)


def random_urdf(rng, n, prismatic=True, fixed=True, tip=True, name="rand"):
    """URDF text of a random serial arm: ``n`` moving joints with random origins (xyz,
    rpy), axes along coordinate axes or arbitrary, some prismatic, fixed joints between
    some of them and a fixed tip link; random inertial data. Returns (text, link names,
    moving joint names)."""
    links, joints, moving = ["base_link"], [], []
    k = 0
    body = []

    def origin():
        xyz = np.where(rng.random(3) < 0.3, 0.0, rng.uniform(-0.4, 0.4, 3))
        kind = rng.integers(0, 3)
        if kind == 0:
            rpy = np.zeros(3)
        elif kind == 1:
            rpy = rng.choice([0.0, np.pi / 2, -np.pi / 2, np.pi], 3)
        else:
            rpy = rng.uniform(-np.pi, np.pi, 3)
        return xyz, rpy

    def add_link(nm):
        m = rng.uniform(0.5, 5)
        d = rng.uniform(0.01, 0.2, 3)
        I = np.diag([d[1] + d[2], d[0] + d[2], d[0] + d[1]])
        c, r = rng.uniform(-0.1, 0.1, 3), rng.uniform(-np.pi, np.pi, 3)
        body.append(f'  <link name="{nm}"><inertial><origin xyz="{_v(c)}" rpy="{_v(r)}"/>'
                    f'<mass value="{float(m)!r}"/><inertia ixx="{float(I[0, 0])!r}" iyy="{float(I[1, 1])!r}" '
                    f'izz="{float(I[2, 2])!r}" ixy="0" ixz="0" iyz="0"/></inertial>'
                    f'<collision><geometry><cylinder radius="0.05" length="0.2"/></geometry>'
                    f'</collision></link>')

    add_link("base_link")
    for i in range(n):
        if fixed and rng.random() < 0.3:
            nm = f"fixed{i}"
            add_link(nm)
            xyz, rpy = origin()
            joints.append(f'  <joint name="fj{i}" type="fixed"><parent link="{links[-1]}"/>'
                          f'<child link="{nm}"/><origin xyz="{_v(xyz)}" rpy="{_v(rpy)}"/></joint>')
            links.append(nm)
        nm = f"link{i + 1}"
        add_link(nm)
        xyz, rpy = origin()
        ax = AXES[rng.integers(0, len(AXES))] if rng.random() < 0.7 else rng.normal(size=3)
        ax = np.asarray(ax, float) / np.linalg.norm(ax)
        tp = "prismatic" if prismatic and rng.random() < 0.25 else \
            ("continuous" if rng.random() < 0.2 else "revolute")
        lim = '' if tp == "continuous" else \
            ('<limit lower="-0.5" upper="0.5" velocity="1" effort="100"/>' if tp == "prismatic"
             else '<limit lower="-3" upper="3" velocity="2" effort="50"/>')
        joints.append(f'  <joint name="j{i + 1}" type="{tp}"><parent link="{links[-1]}"/>'
                      f'<child link="{nm}"/><origin xyz="{_v(xyz)}" rpy="{_v(rpy)}"/>'
                      f'<axis xyz="{_v(ax)}"/>{lim}</joint>')
        links.append(nm)
        moving.append(f"j{i + 1}")
    if tip:
        add_link("tip")
        xyz, rpy = origin()
        joints.append(f'  <joint name="tipj" type="fixed"><parent link="{links[-1]}"/>'
                      f'<child link="tip"/><origin xyz="{_v(xyz)}" rpy="{_v(rpy)}"/></joint>')
        links.append("tip")
    text = f'<?xml version="1.0"?>\n<robot name="{name}">\n' + "\n".join(body + joints) + \
        "\n</robot>\n"
    return text, links, moving


def random_q(model, rng, N):
    lo = np.maximum(model.q_min, -3.0)
    hi = np.minimum(model.q_max, 3.0)
    return rng.uniform(lo, hi, (N, model.n))


__all__ = ["random_urdf", "random_q", "matrix_rpy"]
