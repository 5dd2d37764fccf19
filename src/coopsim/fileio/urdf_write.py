"""Writing URDF: a DH model as a URDF robot (same tool poses, same inertial data).

:func:`model_urdf` turns a coopsim DH model (standard or modified) into URDF text whose
tip link is the model's tool frame: ``forward_kinematics`` of the DH model and of the
URDF loaded back give the same poses (the tests check this for the Rhino and the PUMA).
Link i's URDF frame is DH frame i-1 turned by q_i (standard DH) or DH frame i without
its ``Tz(d_i)`` (modified DH); see :func:`coopsim.robots.chain.dh_joint_origins`.
"""

from __future__ import annotations

from xml.sax.saxutils import quoteattr

import numpy as np

from coopsim.robots.chain import dh_joint_origins, matrix_rpy


def _f(v) -> str:
    """A number written so that it reads back to the same double."""
    v = float(v)
    return "0" if v == 0.0 else repr(v)


def _vec(v) -> str:
    return " ".join(_f(x) for x in v)


def origin_xml(X, indent="    ") -> str:
    """``<origin xyz rpy>`` of a 4 x 4 transform."""
    X = np.asarray(X, dtype=float)
    return f'{indent}<origin xyz="{_vec(X[:3, 3])}" rpy="{_vec(matrix_rpy(X[:3, :3]))}"/>\n'


def inertial_xml(mass, X_LC, inertia, indent="    ") -> str:
    I = np.asarray(inertia, dtype=float)
    return (f"{indent}<inertial>\n" + origin_xml(X_LC, indent + "  ")
            + f'{indent}  <mass value="{_f(mass)}"/>\n'
            + f'{indent}  <inertia ixx="{_f(I[0, 0])}" ixy="{_f(I[0, 1])}" '
              f'ixz="{_f(I[0, 2])}" iyy="{_f(I[1, 1])}" iyz="{_f(I[1, 2])}" '
              f'izz="{_f(I[2, 2])}"/>\n'
            + f"{indent}</inertial>\n")


def _cylinder_xml(seg, r) -> str:
    """``<visual>`` and ``<collision>`` of a cylinder of radius ``r`` from the link frame's
    origin to the point ``seg`` (3,), its z axis along the segment."""
    seg = np.asarray(seg, dtype=float)
    L = float(np.linalg.norm(seg))
    z = seg / L
    ref = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(ref, z)
    x /= np.linalg.norm(x)
    X = np.eye(4)
    X[:3, :3] = np.column_stack([x, np.cross(z, x), z])
    X[:3, 3] = seg / 2
    geo = f'        <cylinder radius="{_f(r)}" length="{_f(L)}"/>\n'
    return "".join(f"    <{kind}>\n" + origin_xml(X, "      ")
                   + f"      <geometry>\n{geo}      </geometry>\n    </{kind}>\n"
                   for kind in ("visual", "collision"))


def _safe(name: str) -> str:
    return "".join(c if c.isalnum() or c in "_-" else "_" for c in name)


def model_urdf(model, robot_name: str | None = None, prefix: str = "") -> str:
    """URDF text of a DH ``model``: links ``base``, ``link1`` .. ``linkN``, ``tool``.

    Joint names are the model's; limits (position, velocity, effort) and link inertial
    data are written; each link gets a cylinder of its radius as visual and collision
    geometry along the segment to the next joint.
    """
    if model.is_chain:
        raise ValueError("model_urdf writes DH models; a URDF model is its own file")
    origins, axes, X_tip, in_link = dh_joint_origins(model)
    p = prefix
    links = [f"{p}base"] + [f"{p}link{i + 1}" for i in range(model.n)] + [f"{p}tool"]
    out = [f'<?xml version="1.0"?>\n<robot name={quoteattr(robot_name or _safe(model.name))}>\n']
    for k, ln in enumerate(links):
        body = ""
        if 1 <= k <= model.n:
            i = k - 1
            X_LC = in_link[i].copy()
            X_LC[:3, 3] = in_link[i][:3, :3] @ model.link_com[i] + in_link[i][:3, 3]
            if model.link_mass[i] > 0 or np.any(model.link_inertia[i]):
                body += inertial_xml(model.link_mass[i], X_LC, model.link_inertia[i])
            # the segment to the next joint (or tool), a cylinder along it
            nxt = origins[i + 1] if i + 1 < model.n else X_tip
            seg = nxt[:3, 3]
            L = float(np.linalg.norm(seg))
            r = float(model.link_radius[i])
            if r > 0 and L <= 1e-9:
                # a zero-length link (joints meeting in one point): a sphere keeps its
                # radius for the collision capsules read back from the file
                geo = f'        <sphere radius="{_f(r)}"/>\n'
                for kind in ("visual", "collision"):
                    body += (f"    <{kind}>\n      <geometry>\n{geo}      </geometry>\n"
                             f"    </{kind}>\n")
            elif L > 1e-9 and r > 0:
                body += _cylinder_xml(seg, r)
        out.append(f"  <link name={quoteattr(ln)}>\n{body}  </link>\n" if body
                   else f"  <link name={quoteattr(ln)}/>\n")
    rev = model.is_revolute
    for i in range(model.n):
        tp = "revolute" if rev[i] else "prismatic"
        vel = model.qd_max[i] if np.isfinite(model.qd_max[i]) else 0.0
        eff = model.tau_max[i] if np.isfinite(model.tau_max[i]) else 0.0
        out.append(f"  <joint name={quoteattr(p + model.joint_names[i])} type=\"{tp}\">\n"
                   f"    <parent link={quoteattr(links[i])}/>\n"
                   f"    <child link={quoteattr(links[i + 1])}/>\n"
                   + origin_xml(origins[i])
                   + f'    <axis xyz="{_vec(axes[i])}"/>\n'
                   f'    <limit lower="{_f(model.q_min[i])}" upper="{_f(model.q_max[i])}" '
                   f'velocity="{_f(vel)}" effort="{_f(eff)}"/>\n'
                   + (f'    <dynamics damping="{_f(model.viscous_friction[i])}" '
                      f'friction="{_f(model.coulomb_friction[i])}"/>\n'
                      if model.viscous_friction[i] or model.coulomb_friction[i] else "")
                   + "  </joint>\n")
    out.append(f"  <joint name={quoteattr(p + 'tool_joint')} type=\"fixed\">\n"
               f"    <parent link={quoteattr(links[model.n])}/>\n"
               f"    <child link={quoteattr(links[-1])}/>\n" + origin_xml(X_tip)
               + "  </joint>\n")
    out.append("</robot>\n")
    return "".join(out)


def opw_urdf(name: str, a1, a2, b, c1, c2, c3, c4, offsets=(0.0,) * 6, signs=(1,) * 6,
             lower=None, upper=None, velocity=None, effort=None, masses=None, radii=None,
             comment: str = "") -> str:
    """URDF text of an OPW arm from its seven lengths, joint offsets and sign corrections
    (the parameters of Brandstoetter et al. 2014, as ROS-Industrial's opw_kinematics
    publishes them: ``q_i = (theta_i + offset_i) * sign_i``, theta the paper's angles).

    Links ``base_link``, ``link_1`` .. ``link_6``, ``tool0`` (the flange, c4 beyond the
    wrist centre). At theta = 0 the arm stands upright: joint 1 about z, joints 2, 3 and
    5 about y, joints 4 and 6 about z. Each joint's offset is a fixed turn about its own
    axis in its origin; its sign the direction of its axis. Inertial data (optional
    ``masses``) are point-like estimates at the middle of each link; geometry cylinders
    of ``radii``.
    """
    off, sg = np.asarray(offsets, float), np.asarray(signs, float)
    axis = [(0, 0, 1), (0, 1, 0), (0, 1, 0), (0, 0, 1), (0, 1, 0), (0, 0, 1)]
    xyz = [(0, 0, 0), (a1, b, c1), (0, 0, c2), (a2, 0, c3), (0, 0, 0), (0, 0, 0)]
    seg = [(0, 0, c1), (0, 0, c2), (a2, 0, c3), (0, 0, 0), (0, 0, 0), (0, 0, c4)]

    def rpy_of(k, t):
        return (0.0, t, 0.0) if axis[k][1] else (0.0, 0.0, t)

    lower = [-np.pi] * 6 if lower is None else lower
    upper = [np.pi] * 6 if upper is None else upper
    velocity = [0.0] * 6 if velocity is None else velocity
    effort = [0.0] * 6 if effort is None else effort
    masses = [0.0] * 6 if masses is None else masses
    radii = [0.05] * 6 if radii is None else radii
    out = ['<?xml version="1.0"?>\n']
    if comment:
        out.append(f"<!-- {comment} -->\n")
    out.append(f"<robot name={quoteattr(name)}>\n  <link name=\"base_link\"/>\n")
    for k in range(6):
        body = ""
        # the segment to the next joint, in this link's frame (for inertia and drawing);
        # the next joint's fixed turn about its own axis does not move its origin
        s = np.asarray(seg[k] if k != 0 else (a1, b, c1), float)
        L = float(np.linalg.norm(s))
        if masses[k] > 0:
            m = float(masses[k])
            r = float(radii[k])
            I = m * (3 * r * r + L * L) / 12 + 1e-6
            X = np.eye(4)
            X[:3, 3] = s / 2
            body += inertial_xml(m, X, np.diag([I, I, max(m * r * r / 2, 1e-6)]))
        if L > 1e-9:
            body += _cylinder_xml(s, radii[k])
        out.append(f"  <link name=\"link_{k + 1}\">\n{body}  </link>\n")
    for k in range(6):
        parent = "base_link" if k == 0 else f"link_{k}"
        X = np.eye(4)
        X[:3, 3] = xyz[k]
        from coopsim.robots.chain import rpy_matrix
        X[:3, :3] = rpy_matrix(rpy_of(k, -off[k]))
        ax = sg[k] * np.asarray(axis[k], float)
        out.append(f"  <joint name=\"joint_{k + 1}\" type=\"revolute\">\n"
                   f"    <parent link=\"{parent}\"/>\n    <child link=\"link_{k + 1}\"/>\n"
                   + origin_xml(X) + f'    <axis xyz="{_vec(ax)}"/>\n'
                   f'    <limit lower="{_f(lower[k])}" upper="{_f(upper[k])}" '
                   f'velocity="{_f(velocity[k])}" effort="{_f(effort[k])}"/>\n  </joint>\n')
    X = np.eye(4)
    X[2, 3] = c4
    out.append("  <link name=\"tool0\"/>\n  <joint name=\"joint_6-tool0\" type=\"fixed\">\n"
               "    <parent link=\"link_6\"/>\n    <child link=\"tool0\"/>\n"
               + origin_xml(X) + "  </joint>\n</robot>\n")
    return "".join(out)


def _prefixed_urdf_robot(model, prefix: str):
    """The ``<link>`` / ``<joint>`` elements of a URDF model's file, below its chain's base
    link, with every link and joint name prefixed; ``(elements, base link name)``."""
    from lxml import etree
    root = etree.fromstring(model.extras["urdf_text"].encode("utf-8"),
                            etree.XMLParser(remove_blank_text=True, resolve_entities=False,
                                            no_network=True))
    base = model.extras.get("base_link") or model.link_names[0]
    links = {el.get("name"): el for el in root.findall("link")}
    joints = root.findall("joint")
    children = {}
    for j in joints:
        children.setdefault(j.find("parent").get("link"), []).append(j)
    keep_links, keep_joints, stack = [], [], [base]
    while stack:
        ln = stack.pop()
        keep_links.append(links[ln])
        for j in children.get(ln, []):
            keep_joints.append(j)
            stack.append(j.find("child").get("link"))
    jnames = {j.get("name") for j in keep_joints}
    for el in keep_links:
        el.set("name", prefix + el.get("name"))
    for j in keep_joints:
        j.set("name", prefix + j.get("name"))
        for end in ("parent", "child"):
            e = j.find(end)
            e.set("link", prefix + e.get("link"))
        mim = j.find("mimic")
        if mim is not None and mim.get("joint") in jnames:
            mim.set("joint", prefix + mim.get("joint"))
    text = "".join("  " + etree.tostring(el, encoding="unicode") + "\n"
                   for el in keep_links + keep_joints)
    return text, prefix + base


def cell_urdf(workcell, name: str | None = None) -> str:
    """The whole workcell as one URDF: a ``world`` link, every robot fixed on its base
    (``X_RB``; link and joint names prefixed ``<robot>__``), the object fixed at its start
    pose (its box or cylinder as geometry, its mass and inertia) and the obstacles as
    fixed boxes. Lengths in m. URDF models keep their own links (meshes referenced as
    in their files); DH models are written by :func:`model_urdf`."""
    out = ['<?xml version="1.0"?>\n',
           f"<robot name={quoteattr(_safe(name or workcell.name or 'cell'))}>\n",
           '  <link name="world"/>\n']

    def fixed(jname, child, X):
        return (f"  <joint name={quoteattr(jname)} type=\"fixed\">\n"
                f"    <parent link=\"world\"/>\n    <child link={quoteattr(child)}/>\n"
                + origin_xml(X) + "  </joint>\n")

    for rp in workcell.robots:
        prefix = _safe(rp.name) + "__"
        m = rp.model
        if m.is_chain and "urdf_text" in m.extras:
            body, base = _prefixed_urdf_robot(m, prefix)
        else:
            text = model_urdf(m, prefix=prefix)
            body = text.split("\n", 2)[2].rsplit("</robot>", 1)[0]
            base = prefix + "base"
        out.append(body)
        out.append(fixed(prefix + "mount", base, rp.X_RB))
    o = workcell.object
    size = np.asarray(o.size, dtype=float)
    if o.shape == "cylinder":
        geo = f'<cylinder radius="{_f(size[0])}" length="{_f(size[1])}"/>'
    else:
        geo = f'<box size="{_vec(size)}"/>'
    X_c = np.eye(4)
    X_c[:3, 3] = np.asarray(o.com, dtype=float)
    oname = _safe(o.name)
    out.append(f"  <link name={quoteattr(oname)}>\n"
               + (inertial_xml(o.mass, X_c, o.inertia) if o.mass > 0 else "")
               + "".join(f"    <{k}>\n      <geometry>{geo}</geometry>\n    </{k}>\n"
                         for k in ("visual", "collision"))
               + "  </link>\n")
    out.append(fixed(oname + "__start", oname, o.X_RP0))
    for ob in workcell.obstacles:
        bname = "obstacle__" + _safe(ob.name)
        geo = f'<box size="{_vec(2 * np.asarray(ob.half_extents, float))}"/>'
        out.append(f"  <link name={quoteattr(bname)}>\n"
                   + "".join(f"    <{k}>\n      <geometry>{geo}</geometry>\n    </{k}>\n"
                             for k in ("visual", "collision"))
                   + "  </link>\n")
        out.append(fixed(bname + "__pose", bname, ob.X_RO))
    out.append("</robot>\n")
    return "".join(out)
