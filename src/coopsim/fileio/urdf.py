"""URDF (and xacro) robot descriptions -> :class:`coopsim.robots.model.RobotModel`.

One serial chain of the URDF's link tree becomes a coopsim robot: from ``base_link``
(default: the tree's root) to ``tip_link`` (default: the single leaf below the base; a
tree that branches needs ``tip_link`` and says so). Revolute, continuous and prismatic
joints move; fixed joints fold into the next joint's placement (or the tool); mimic,
floating and planar joints on the chain are refused. ``<limit>`` gives the joint limits
(position, ``velocity`` -> speed limit, ``effort`` -> torque/force limit), ``<inertial>``
the link masses, centres of mass and inertias (moved into the kernels' frames, see
:mod:`coopsim.robots.chain`; links fixed to a chain link are merged into it).

Parsing: yourdfpy, chosen over urdf-parser-py because it is maintained, reads the same
files without ROS, gives its own forward kinematics (the tests compare coopsim's against
it) and loads meshes through trimesh (the viewer's link meshes). Its parser expects a
well-formed file and raises bare exceptions on missing attributes, and it reads broken
XML in a "recover" mode, so this module first checks the XML itself (lxml, with line
numbers): every error is one :class:`InputError` naming the file, the line and the
element (``link 'forearm'``, ``joint 'elbow'``).

xacro files (``.xacro``, ``.urdf.xacro``) are expanded with xacrodoc (no ROS needed),
an optional dependency: ``pip install 'coopsim[urdf]'``.
"""

from __future__ import annotations

import io
import math
from pathlib import Path

import numpy as np

from coopsim.errors import InputError
from coopsim.units import Units
from coopsim.fileio.yamlsrc import MAX_ABS, check_name
from coopsim.robots.chain import chain_transforms, combine_inertials, inertial_in_frame
from coopsim.robots.model import CHAIN, PRISMATIC, REVOLUTE, RobotModel

URDF_SUFFIXES = (".urdf", ".xacro")
MOVING = {"revolute": REVOLUTE, "continuous": REVOLUTE, "prismatic": PRISMATIC}
KNOWN_TYPES = set(MOVING) | {"fixed", "floating", "planar"}

#: Limits given to a continuous joint (no limits in the file): a full turn each way, so
#: that limit margins and the IK's choice of turn stay finite.
CONTINUOUS_LIMIT = 2 * math.pi

#: Capsule radius of a link whose URDF gives no collision or visual primitive (m).
DEFAULT_LINK_RADIUS = 0.04

#: Moving joints of one chain at most (the file may hold more links and joints).
MAX_CHAIN_JOINTS = 64

#: Relative tolerance of the inertia's triangle inequality (values rounded in the file).
INERTIA_RTOL = 1e-6

#: Units of URDF models for reports: lengths in m, angles in degrees.
URDF_UNITS = Units(length="m", angle="deg", mass="kg")


def is_urdf_path(path) -> bool:
    """True for a ``.urdf`` / ``.xacro`` file name."""
    s = str(path).lower()
    return s.endswith(URDF_SUFFIXES)


class _Doc:
    """The parsed XML with line numbers, for error messages."""

    def __init__(self, name: str, root):
        self.name = name
        self.root = root

    def error(self, message: str, element=None, what: str | None = None) -> InputError:
        line = getattr(element, "sourceline", None) if element is not None else None
        return InputError(message, what, self.name, line)


def _check_name(doc, el, what):
    """A robot, link or joint name: no control characters, at most 200 characters."""
    nm = el.get("name")
    if nm is None and what == "robot":
        return
    try:
        check_name(nm)
    except ValueError as exc:
        raise doc.error(f"{what} name: {exc}", el,
                        None if what == "robot" else _label(el)) from None


class InertiaWarning(UserWarning):
    """A link's inertial data no rigid body has (kept as given: see _check_elements)."""


def _warn(doc, el, link, message):
    import warnings
    from coopsim.errors import printable
    line = getattr(el, "sourceline", None)
    where = f"{doc.name}:{line}" if line else doc.name
    warnings.warn(f"{printable(where)}: {printable(_label(link))}: {message}", InertiaWarning,
                  stacklevel=5)


def _label(el) -> str:
    return f"{el.tag} {el.get('name')!r}" if el.get("name") is not None else el.tag


def _numbers(doc, el, attr, count, owner, default=None):
    raw = el.get(attr)
    if raw is None:
        if default is None:
            raise doc.error(f"<{el.tag}> needs {attr}=\"...\"", el, _label(owner))
        return np.asarray(default, dtype=float)
    try:
        vals = np.array([float(v) for v in raw.split()], dtype=float)
    except ValueError:
        raise doc.error(f"<{el.tag} {attr}=\"{raw}\">: not numbers", el, _label(owner)) from None
    if vals.shape != (count,) or not np.all(np.isfinite(vals)):
        raise doc.error(f"<{el.tag} {attr}=\"{raw}\">: expected {count} finite numbers", el,
                        _label(owner))
    # the bound of task and model files: products of such numbers (inertias moved along
    # origins, squared lengths) never overflow
    if np.any(np.abs(vals) > MAX_ABS):
        big = float(vals[np.argmax(np.abs(vals))])
        raise doc.error(f"<{el.tag} {attr}=\"{raw}\">: number {big:g} out of range "
                        f"(|x| <= {MAX_ABS:g})", el, _label(owner))
    return vals


def _number(doc, el, attr, owner, default=None):
    return float(_numbers(doc, el, attr, 1, owner, None if default is None else [default])[0])


#: Largest URDF (or xacro) file read (bytes): checked before reading, like the YAML
#: files' limit; a URDF of a whole robot with inline data is at most a few MB.
MAX_URDF_BYTES = 32 * 1024 * 1024


def _read_text(path: Path) -> str:
    name = str(path)
    # a regular file of bounded size, checked before reading (a FIFO would block, a
    # device such as /dev/zero would be read until memory runs out)
    from coopsim.fileio.yamlsrc import read_bytes_file
    data = read_bytes_file(path, MAX_URDF_BYTES, "URDF file")
    if name.lower().endswith(".xacro"):
        try:
            from xacrodoc import XacroDoc
        except ImportError:
            raise InputError("a xacro file needs the xacrodoc package to expand it (no ROS "
                             "needed): pip install 'coopsim[urdf]' or pip install xacrodoc; "
                             "or expand it first with `xacro FILE > robot.urdf`",
                             None, name) from None
        try:
            return XacroDoc.from_file(name).to_urdf_string()
        except Exception as exc:  # xacrodoc raises many kinds; report the first line
            msg = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
            raise InputError(f"xacro expansion failed: {msg}", None, name) from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[:exc.start].count(b"\n") + 1
        raise InputError(f"cannot read the URDF file: not UTF-8 text: byte "
                         f"0x{data[exc.start]:02x} cannot be decoded", None, name,
                         line) from None


def _parse_xml(text: str, name: str):
    from lxml import etree
    parser = etree.XMLParser(remove_blank_text=True, resolve_entities=False, no_network=True,
                             huge_tree=False)
    try:
        root = etree.parse(io.BytesIO(text.encode("utf-8")), parser).getroot()
    except etree.XMLSyntaxError as exc:
        line = exc.position[0] if getattr(exc, "position", None) else None
        raise InputError(f"malformed XML: {exc.msg}", None, name, line) from None
    if root.tag != "robot":
        raise InputError(f"the root element is <{root.tag}>, not <robot>", None, name,
                         root.sourceline)
    # a DTD is no part of URDF: its entities (internal ones that multiply, external ones
    # that name files or URLs) are refused rather than left to the second parser
    # (yourdfpy's), which would resolve internal ones
    docinfo = root.getroottree().docinfo
    if docinfo.doctype or docinfo.internalDTD is not None:
        at = text.find("<!DOCTYPE")
        raise InputError("a <!DOCTYPE> (DTD, entity declarations) is not allowed in a URDF "
                         "file", None, name, text.count("\n", 0, at) + 1 if at >= 0 else None)
    return _Doc(name, root)


def _check_elements(doc: _Doc):
    """Every attribute the yourdfpy parser reads, checked with its line (see module)."""
    links, joints = {}, {}
    _check_name(doc, doc.root, "robot")
    for el in doc.root.findall("link"):
        nm = el.get("name")
        if not nm:
            raise doc.error("<link> without a name", el)
        _check_name(doc, el, "link")
        if nm in links:
            raise doc.error(f"duplicate link name {nm!r} (first on line "
                            f"{links[nm].sourceline})", el, _label(el))
        links[nm] = el
        for kind in ("visual", "collision"):
            for g in el.findall(kind):
                o = g.find("origin")
                if o is not None:
                    _numbers(doc, o, "xyz", 3, el, [0, 0, 0])
                    _numbers(doc, o, "rpy", 3, el, [0, 0, 0])
                geo = g.find("geometry")
                if geo is None or len(geo) == 0:
                    raise doc.error(f"<{kind}> without a <geometry> shape", g, _label(el))
                shape = geo[0]
                if shape.tag == "box":
                    size = _numbers(doc, shape, "size", 3, el)
                    if np.any(size < 0):
                        raise doc.error("box size must be >= 0", shape, _label(el))
                elif shape.tag in ("cylinder", "sphere"):
                    if shape.tag == "cylinder" and _number(doc, shape, "length", el) < 0:
                        raise doc.error("cylinder length must be >= 0", shape, _label(el))
                    if _number(doc, shape, "radius", el) < 0:
                        raise doc.error(f"{shape.tag} radius must be >= 0", shape, _label(el))
                elif shape.tag == "mesh":
                    if not shape.get("filename"):
                        raise doc.error("<mesh> needs filename=\"...\"", shape, _label(el))
                    if shape.get("scale") is not None and not np.all(
                            _numbers(doc, shape, "scale", 3, el)):
                        raise doc.error(f"<mesh scale=\"{shape.get('scale')}\">: a zero "
                                        f"factor flattens the mesh", shape, _label(el))
                else:
                    raise doc.error(f"unknown geometry <{shape.tag}> (box, cylinder, sphere "
                                    f"or mesh)", shape, _label(el))
        inertial = el.find("inertial")
        if inertial is not None:
            o = inertial.find("origin")
            if o is not None:
                _numbers(doc, o, "xyz", 3, el, [0, 0, 0])
                _numbers(doc, o, "rpy", 3, el, [0, 0, 0])
            m = inertial.find("mass")
            if m is None:
                raise doc.error("<inertial> without <mass value=...>", inertial, _label(el))
            mass = _number(doc, m, "value", el)
            if mass < 0:
                raise doc.error(f"negative mass {mass:g} kg", m, _label(el))
            I = inertial.find("inertia")
            if I is None:
                raise doc.error("<inertial> without <inertia ixx= ... izz=>", inertial,
                                _label(el))
            vals = {k: _number(doc, I, k, el, 0.0 if k in ("ixy", "ixz", "iyz") else None)
                    for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")}
            M = np.array([[vals["ixx"], vals["ixy"], vals["ixz"]],
                          [vals["ixy"], vals["iyy"], vals["iyz"]],
                          [vals["ixz"], vals["iyz"], vals["izz"]]])
            scale = max(1.0, float(np.abs(M).max()))
            eig = np.linalg.eigvalsh(M)
            if eig.min() < -1e-12 * scale:
                raise doc.error(f"inertia is not positive semi-definite (eigenvalue "
                                f"{eig.min():.3g})", I, _label(el))
            # the principal moments of a body: each at most the sum of the other two
            # (equal for a flat one; a relative 1e-6 is left for rounded file values).
            # Published arm data breaks it (the Puma 560's, shipped, and its URDF export:
            # link 1 is given its axis' moment only, and no mass), where only the moment
            # about the joint axis matters, so this warns and keeps the file's numbers
            if eig[0] + eig[1] < eig[2] * (1 - INERTIA_RTOL) - 1e-12 * scale:
                _warn(doc, I, el, f"inertia violates the triangle inequality: principal "
                                  f"moments {eig[0]:.4g} + {eig[1]:.4g} < {eig[2]:.4g} (no "
                                  f"rigid body has them); used as given")
            if mass == 0 and np.any(M):
                _warn(doc, m, el, "mass 0 kg with a non-zero inertia; used as given")
    for el in doc.root.findall("joint"):
        nm = el.get("name")
        if not nm:
            raise doc.error("<joint> without a name", el)
        _check_name(doc, el, "joint")
        if nm in joints:
            raise doc.error(f"duplicate joint name {nm!r} (first on line "
                            f"{joints[nm].sourceline})", el, _label(el))
        joints[nm] = el
        tp = el.get("type")
        if tp not in KNOWN_TYPES:
            raise doc.error(f"unknown joint type {tp!r} (revolute, continuous, prismatic, "
                            f"fixed, floating or planar)", el, _label(el))
        for end in ("parent", "child"):
            e = el.find(end)
            if e is None or not e.get("link"):
                raise doc.error(f"<{end} link=\"...\"/> missing", el, _label(el))
            if e.get("link") not in links:
                raise doc.error(f"{end} link {e.get('link')!r} is not defined", e, _label(el))
        o = el.find("origin")
        if o is not None:
            _numbers(doc, o, "xyz", 3, el, [0, 0, 0])
            _numbers(doc, o, "rpy", 3, el, [0, 0, 0])
        ax = el.find("axis")
        if ax is not None:
            v = _numbers(doc, ax, "xyz", 3, el, [1, 0, 0])
            if np.linalg.norm(v) < 1e-9:
                raise doc.error("joint axis is zero", ax, _label(el))
        lim = el.find("limit")
        if lim is not None:
            for k in ("lower", "upper", "velocity", "effort"):
                if lim.get(k) is not None:
                    _number(doc, lim, k, el)
            lo, hi = lim.get("lower"), lim.get("upper")
            if tp in ("revolute", "prismatic") and lo is not None and hi is not None \
                    and float(lo) >= float(hi):
                raise doc.error(f"limits inverted or empty: lower {float(lo):g} >= upper "
                                f"{float(hi):g}", lim, _label(el))
            for k in ("velocity", "effort"):
                if lim.get(k) is not None and float(lim.get(k)) < 0:
                    raise doc.error(f"{k} limit {float(lim.get(k)):g} is negative", lim,
                                    _label(el))
        elif tp in ("revolute", "prismatic"):
            raise doc.error(f"a {tp} joint needs <limit lower=\"...\" upper=\"...\" "
                            f"velocity=\"...\" effort=\"...\"/>", el, _label(el))
        dyn = el.find("dynamics")
        if dyn is not None:
            for k in ("damping", "friction"):
                if dyn.get(k) is not None and _number(doc, dyn, k, el) < 0:
                    raise doc.error(f"{k} {float(dyn.get(k)):g} is negative", dyn, _label(el))
        mim = el.find("mimic")
        if mim is not None:
            if not mim.get("joint"):
                raise doc.error("<mimic> needs joint=\"...\"", mim, _label(el))
            for k in ("multiplier", "offset"):
                if mim.get(k) is not None:
                    _number(doc, mim, k, el)
    if not links:
        raise doc.error("the robot has no <link>", doc.root)
    return links, joints


def _tree(doc, links, joints):
    """parent joint of each link, children of each link; loops and forests refused."""
    parent_joint, children = {}, {nm: [] for nm in links}
    for nm, el in joints.items():
        child = el.find("child").get("link")
        par = el.find("parent").get("link")
        if child in parent_joint:
            raise doc.error(f"link {child!r} has two parent joints ({parent_joint[child]!r} "
                            f"and {nm!r}): a loop, which a URDF tree cannot have", el,
                            _label(el))
        if child == par:
            raise doc.error(f"joint connects link {par!r} to itself (a loop)", el, _label(el))
        parent_joint[child] = nm
        children[par].append(nm)
    roots = [nm for nm in links if nm not in parent_joint]
    if not roots:
        raise doc.error("every link has a parent joint: the joints form a loop", doc.root)
    # a loop not reachable from the root: links never reached
    seen, stack = set(), list(roots)
    while stack:
        ln = stack.pop()
        seen.add(ln)
        stack.extend(joints[j].find("child").get("link") for j in children[ln])
    lost = [nm for nm in links if nm not in seen]
    if lost:
        raise doc.error(f"links {', '.join(map(repr, lost[:4]))} form a loop of joints "
                        f"(not connected to the root {roots[0]!r})", links[lost[0]],
                        _label(links[lost[0]]))
    return parent_joint, children, roots


def _child(joints, j):
    return joints[j].find("child").get("link")


def _pick_chain(doc, links, joints, parent_joint, children, roots, base_link, tip_link):
    if base_link is None:
        if len(roots) > 1:
            raise doc.error(f"the file holds {len(roots)} separate trees (roots "
                            f"{', '.join(map(repr, roots[:4]))}): give base_link", doc.root)
        base_link = roots[0]
    elif base_link not in links:
        raise doc.error(f"base_link {base_link!r} is not a link of this robot (links: "
                        f"{', '.join(list(links)[:8])}{' ...' if len(links) > 8 else ''})",
                        doc.root)
    if tip_link is None:
        ln = base_link
        while children[ln]:
            if len(children[ln]) > 1:
                leaves = []
                stack = [base_link]
                while stack:
                    k = stack.pop()
                    if not children[k]:
                        leaves.append(k)
                    stack.extend(_child(joints, j) for j in children[k])
                raise doc.error(
                    f"the robot branches at link {ln!r} (joints "
                    f"{', '.join(map(repr, children[ln]))}): give tip_link, one of "
                    f"{', '.join(map(repr, sorted(leaves)[:8]))} or a link before them",
                    links[ln], _label(links[ln]))
            ln = _child(joints, children[ln][0])
        tip_link = ln
    elif tip_link not in links:
        raise doc.error(f"tip_link {tip_link!r} is not a link of this robot", doc.root)
    path = []
    ln = tip_link
    while ln != base_link:
        if ln not in parent_joint:
            raise doc.error(f"tip_link {tip_link!r} is not below base_link {base_link!r}",
                            links[tip_link], _label(links[tip_link]))
        path.append(parent_joint[ln])
        ln = joints[parent_joint[ln]].find("parent").get("link")
    path.reverse()
    moving = [j for j in path if joints[j].get("type") in MOVING]
    if len(moving) > MAX_CHAIN_JOINTS:
        el = joints[moving[MAX_CHAIN_JOINTS]]
        raise doc.error(f"the chain from {base_link!r} to {tip_link!r} has {len(moving)} "
                        f"moving joints, more than {MAX_CHAIN_JOINTS}", el, _label(el))
    for j in moving:                  # they name trajectory.csv's columns
        nm = joints[j].get("name")
        try:
            check_name(nm, column=True)
        except ValueError as exc:
            raise doc.error(f"joint name: {exc}", joints[j], _label(joints[j])) from None
    return base_link, tip_link, path


def _link_radius(link, X_FL=None) -> float | None:
    """A capsule radius from a link's collision (or else visual) primitives."""
    best = None
    for kind in ("collision", "visual"):
        for g in link.findall(kind):
            shape = g.find("geometry")[0]
            if shape.tag in ("cylinder", "sphere"):
                r = float(shape.get("radius"))
            elif shape.tag == "box":
                s = sorted(float(v) for v in shape.get("size").split())
                r = 0.5 * math.hypot(s[0], s[1])
            else:
                continue
            best = r if best is None else max(best, r)
        if best is not None:
            return best
    return None


def load_urdf(path, base_link: str | None = None, tip_link: str | None = None,
              package_dirs=None, name: str | None = None, geometry=None) -> RobotModel:
    """A coopsim robot from one chain of a URDF (or xacro) file.

    Parameters
    ----------
    path : str or Path
    base_link, tip_link : str, optional
        The chain's ends (defaults: the root link; the single leaf below the base).
    package_dirs : list of paths, optional
        Folders that hold ``package://NAME/...`` resources (meshes); searched before
        ``ROS_PACKAGE_PATH`` and the URDF's own folders
        (:mod:`coopsim.fileio.urdf_geometry`). Collision meshes give the links' fitted
        capsules; visual meshes are read when the viewer draws the robot. A mesh that
        cannot be found warns once and its link keeps a capsule along its joints.
    name : str, optional
        The model's name (default: the URDF's robot name).
    geometry : path, optional
        A geometry side file that replaces named links' collision shapes by capsules
        (default: ``ROBOT.geometry.yaml`` next to the URDF, when it exists).

    Returns
    -------
    RobotModel
        ``convention="chain"``; ``joint_names`` are the chain's moving joints from base to
        tip (the order of ``q``); ``forward_kinematics(model, q)`` is the tip link's frame
        in the base link's frame.
    """
    path = Path(path)
    src_name = str(path)
    text = _read_text(path)
    doc = _parse_xml(text, src_name)
    links, joints = _check_elements(doc)
    parent_joint, children, roots = _tree(doc, links, joints)
    base_link, tip_link, path_joints = _pick_chain(doc, links, joints, parent_joint,
                                                   children, roots, base_link, tip_link)
    try:
        import yourdfpy
    except ImportError:  # pragma: no cover - a dependency of the package
        raise InputError("reading URDF files needs the yourdfpy package: pip install yourdfpy",
                         None, src_name) from None
    try:
        robot = yourdfpy.URDF.load(io.BytesIO(text.encode("utf-8")), build_scene_graph=False,
                                   load_meshes=False).robot
    except Exception as exc:  # checked above; anything left is the parser's own complaint
        raise InputError(f"URDF parser: {exc}", None, src_name) from None
    jmap = {j.name: j for j in robot.joints}
    lmap = {ln.name: ln for ln in robot.links}

    # --- moving joints, fixed ones folded in ---------------------------------------------
    origins, axes, names, types, moving_links = [], [], [], [], []
    q_min, q_max, qd_max, tau_max, damping, friction = [], [], [], [], [], []
    pending = np.eye(4)
    for jn in path_joints:
        j = jmap[jn]
        el = joints[jn]
        O = np.eye(4) if j.origin is None else np.asarray(j.origin, dtype=float)
        if j.type == "fixed":
            pending = pending @ O
            continue
        if j.type in ("floating", "planar"):
            raise doc.error(f"a {j.type} joint on the chain from {base_link!r} to "
                            f"{tip_link!r}: coopsim arms have revolute, continuous, prismatic "
                            f"and fixed joints only", el, _label(el))
        if j.mimic is not None:
            raise doc.error(f"mimic joint (follows {j.mimic.joint!r}) on the chain: coopsim "
                            f"moves every chain joint on its own; make it a separate joint or "
                            f"end the chain before it (tip_link)", el.find("mimic"), _label(el))
        ax = np.array([1.0, 0.0, 0.0]) if j.axis is None else np.asarray(j.axis, dtype=float)
        origins.append(pending @ O)
        pending = np.eye(4)
        axes.append(ax / np.linalg.norm(ax))
        names.append(jn)
        types.append(MOVING[j.type])
        moving_links.append(j.child)
        lim = j.limit
        if j.type == "continuous":
            lo, hi = -CONTINUOUS_LIMIT, CONTINUOUS_LIMIT
        else:
            lo = lim.lower if lim.lower is not None else 0.0
            hi = lim.upper if lim.upper is not None else 0.0
            if not lo < hi:
                raise doc.error(f"limits inverted or empty: lower {lo:g} >= upper {hi:g}",
                                el.find("limit"), _label(el))
        q_min.append(lo)
        q_max.append(hi)
        v = None if lim is None else lim.velocity
        e = None if lim is None else lim.effort
        qd_max.append(v if v is not None and v > 0 else np.inf)
        tau_max.append(e if e is not None and e > 0 else np.inf)
        dyn = j.dynamics
        damping.append(float(dyn.damping or 0.0) if dyn is not None else 0.0)
        friction.append(float(dyn.friction or 0.0) if dyn is not None else 0.0)
    n = len(names)
    if n == 0:
        raise doc.error(f"no moving joint between {base_link!r} and {tip_link!r}", doc.root)
    joint_T, X_base, X_link = chain_transforms(np.array(origins), np.array(axes), pending)

    # --- inertial data: each moving link with the links fixed to it --------------------
    on_chain = set(path_joints)
    skipped = []
    mass, com, inertia, radius = np.zeros(n), np.zeros((n, 3)), np.zeros((n, 3, 3)), []

    def rigid_links(start):
        """(link name, its frame in the start link's frame) for links fixed to start."""
        out, stack = [], [(start, np.eye(4))]
        while stack:
            ln, X = stack.pop()
            out.append((ln, X))
            for jn in children[ln]:
                j = jmap[jn]
                O = np.eye(4) if j.origin is None else np.asarray(j.origin, dtype=float)
                if j.type == "fixed":
                    stack.append((j.child, X @ O))
                elif jn not in on_chain:
                    skipped.append(j.child)
        return out

    from coopsim.fileio.urdf_geometry import (MeshResolver, collision_capsule,
                                              package_search_dirs, read_side_file,
                                              side_file_for, visual_specs)
    resolver = MeshResolver(path, package_search_dirs(path, package_dirs), src_name)
    groups = [rigid_links(ln) for ln in moving_links]
    base_group = [(lk, X) for lk, X in rigid_links(base_link)]
    side = Path(geometry) if geometry is not None else side_file_for(path)
    overrides = {}
    if side is not None:
        overrides = read_side_file(side, {lk for g in groups + [base_group] for lk, _ in g})
    # per moving link i: capsules (p, q, r) in kernel frame i + 1, and whether it keeps
    # the capsule along its joints (no collision shape anywhere on it, or a mesh missing)
    link_capsules, along_joints = [], []
    for i, ln in enumerate(moving_links):
        items = []
        r_best = None
        caps, fallback, any_shape = [], False, False
        for lk, X_start_lk in groups[i]:
            link = lmap[lk]
            r = _link_radius(links[lk])
            if r is not None:
                r_best = r if r_best is None else max(r_best, r)
            X_F_lk = X_link[i] @ X_start_lk
            if lk in overrides:
                any_shape = True
                for a, b, rc in overrides[lk]:
                    caps.append((X_F_lk[:3, :3] @ a + X_F_lk[:3, 3],
                                 X_F_lk[:3, :3] @ b + X_F_lk[:3, 3], float(rc)))
            else:
                c = collision_capsule(links[lk], X_F_lk, resolver)
                if isinstance(c, str):          # a mesh is missing: fall back
                    fallback = True
                elif c is not None:
                    any_shape = True
                    caps.append(c)
            if link.inertial is None or (not link.inertial.mass and not np.any(
                    link.inertial.inertia)):
                continue
            X_LC = np.eye(4) if link.inertial.origin is None else link.inertial.origin
            items.append(inertial_in_frame(X_link[i] @ X_start_lk, link.inertial.mass or 0.0,
                                           X_LC, link.inertial.inertia))
        if items:
            mass[i], com[i], inertia[i] = combine_inertials(items)
        keep_joints = fallback or not any_shape
        link_capsules.append(tuple((np.asarray(p, float), np.asarray(q, float), float(rc))
                                   for p, q, rc in caps))
        along_joints.append(keep_joints)
        r_fit = max((c[2] for c in caps), default=None)
        if keep_joints or r_fit is None:
            radius.append(DEFAULT_LINK_RADIUS if r_best is None else r_best)
        else:
            radius.append(r_fit)
    # visual shapes for drawing: the base link's (and links fixed to it) in joint frame 0,
    # link i's in joint frame i + 1; read only when the viewer draws them
    X_0_base = np.linalg.inv(X_base)
    from coopsim.fileio.urdf_geometry import base_capsules
    base_caps = base_capsules(base_group, X_0_base, links, overrides, resolver)
    visuals = visual_specs([(0, [(lk, X_0_base @ X) for lk, X in base_group])]
                           + [(i + 1, [(lk, X_link[i] @ X) for lk, X in g])
                              for i, g in enumerate(groups)], links)
    # link i's capsule runs from frame i-1 to frame i (joint i to joint i+1, the last to
    # the tip)
    seg = np.linalg.norm(joint_T[:, :3, 3], axis=1)
    notes = [f"URDF {path.name}: chain {base_link} -> {tip_link} ({n} moving joints"
             f"{', fixed joints folded in' if len(path_joints) > n else ''})."]
    fitted = [ln for ln, a in zip(moving_links, along_joints) if not a]
    joints_only = [ln for ln, a in zip(moving_links, along_joints) if a]
    notes.append("Collision capsules: "
                 + (f"fitted to the collision shapes of {', '.join(fitted)}" if fitted else "")
                 + ("; " if fitted and joints_only else "")
                 + (f"along the joints for {', '.join(joints_only)}" if joints_only else "")
                 + (f" (side file {Path(side).name})" if side is not None else "") + ".")
    skipped = [s for s in skipped if s not in moving_links]
    if skipped:
        notes.append(f"Links off the chain, not in the dynamics: {', '.join(sorted(set(skipped)))}.")
    extras = {"urdf_path": str(path.resolve()), "urdf_text": text,
              "origins": np.array(origins), "axes": np.array(axes), "X_tip": pending,
              "base_link": base_link, "tip_link": tip_link, "chain_joints": tuple(path_joints),
              "package_dirs": tuple(str(p) for p in (package_dirs or ())),
              "link_capsules": tuple(link_capsules), "along_joints": tuple(along_joints),
              "base_capsules": base_caps,
              "geometry_file": None if side is None else str(side),
              "visual_specs": visuals,
              "link_groups": tuple(tuple(lk for lk, _ in g) for g in groups)}
    return RobotModel(
        name=name or robot.name or path.stem, joint_names=tuple(names),
        joint_types=tuple(types), a=np.zeros(n), alpha=np.zeros(n), d=seg,
        theta=np.zeros(n), q_min=np.array(q_min, float), q_max=np.array(q_max, float),
        qd_max=np.array(qd_max, float), tau_max=np.array(tau_max, float),
        link_mass=mass, link_com=com, link_inertia=inertia,
        link_radius=np.array(radius, float), gear_ratio=np.ones(n),
        encoder_counts=np.ones(n), motor_inertia=np.zeros(n),
        viscous_friction=np.array(damping, float), coulomb_friction=np.array(friction, float),
        X_base=X_base, X_tool=np.eye(4), convention=CHAIN, units=URDF_UNITS,
        notes=" ".join(notes), source=src_name, joint_T=joint_T, X_link=X_link,
        link_names=(base_link, *moving_links), extras=extras)


def package_search_dirs(urdf_path, package_dirs=None) -> list[Path]:
    """Folders searched for ``package://NAME/...`` (see
    :func:`coopsim.fileio.urdf_geometry.package_search_dirs`)."""
    from coopsim.fileio.urdf_geometry import package_search_dirs as _dirs
    return _dirs(urdf_path, package_dirs)
