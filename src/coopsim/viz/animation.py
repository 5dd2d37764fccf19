"""Animation export of a plan (``.gif`` / ``.mp4``): the viewer's scene, shaded, in real time.

The frames show what the HTML viewer shows, from the same display data
(:func:`coopsim.viz.viewer_data`): links as shaded cylinders with joint balls, base
plates, grippers, the object with its orientation marks, obstacles, the floor grid,
the labelled reference frame, the closest pair's line with its distance, links or
robots with a status bit in red, and under the picture the phase names and one lane
per robot with its violations by kind, a cursor at the frame's time.

How it is drawn: a small software renderer in numpy and Pillow, no 3D library and no
browser, so it works after a plain install and takes well under a second per ten
seconds of plan. Every solid is made of planar quads (triangles repeat a corner);
per frame all quads are moved, projected through a pinhole camera fitted to the cell's
bounding box (the viewer's presets), back faces dropped, each lit by a key light and
a head light (Lambert), then painted from the farthest to the nearest (painter's
algorithm: good for the convex, mostly separate bodies of a cell; two bodies that
overlap deeply may be drawn in the wrong order where they cross). The picture is
drawn at twice the size and halved (anti-aliasing). matplotlib's 3D axes, used before,
took 0.1 to 0.5 s per frame and drew stick figures.

Timing: frame ``k`` shows the plan at ``t0 + k / fps`` (the last sample at or before
it), so a plan of duration ``D`` gives ``floor(D * fps) + 1`` frames that play in real
time; ``.mp4`` at a constant ``fps`` (ffmpeg from imageio-ffmpeg), ``.gif`` with each
frame's delay rounded to the format's 10 ms so that the delays add up to the plan's
time (not ``1 / fps`` rounded per frame, which drifts).
"""

from __future__ import annotations

import functools
import math
from pathlib import Path

import numpy as np

from coopsim.errors import InputError
from coopsim.planning.plan import Plan
from coopsim.viz._data import PHASE_LABELS, viewer_data
from coopsim.viz._ffmpeg import ffmpeg_exe
from coopsim.viz._io import atomic_path

RED = "#e0162b"
OBJECT_COLOR = "#c9a063"
MARK_COLOR = "#3b2a14"
OBSTACLE_COLOR = "#8d97a3"
CLOSEST_COLOR = "#c2008a"
PHASE_COLORS = ["#9aa5b1", "#5b8def", "#2fb380", "#e6a23c", "#b07cd8", "#7f8c8d"]
AXIS_COLORS = ["#d7301f", "#1a9850", "#2b59c3"]
BACKGROUND = (238, 241, 245)
FOV_DEG = 40.0
SIDES = 12                       # facets of a cylinder
VIEWS = {"front": (-1.0, 0.0, 0.0), "side": (0.0, -1.0, 0.0), "top": (0.0, -1e-3, 1.0),
         "iso": (-1.0, -1.0, 0.8)}


def _rgb(color: str) -> np.ndarray:
    c = color.lstrip("#")
    return np.array([int(c[i:i + 2], 16) for i in (0, 2, 4)], dtype=float)


def frame_times(t, fps: float) -> np.ndarray:
    """The animation's frame times ``t0 + k / fps``, ``k = 0 .. floor(D fps)`` (s)."""
    t = np.asarray(t, dtype=float)
    if not (isinstance(fps, (int, float, np.integer, np.floating)) and math.isfinite(fps)
            and fps > 0):
        raise InputError(f"expected a finite number of frames per second > 0, got {fps!r}",
                         field="fps")
    if len(t) == 0:
        raise InputError("the plan has no samples", field="t")
    D = float(t[-1] - t[0])
    n = int(math.floor(D * fps + 1e-9)) + 1
    return t[0] + np.arange(n) / float(fps)


def gif_delays_ms(n_frames: int, fps: float) -> list[int]:
    """Per-frame GIF delays (ms, multiples of 10) whose running sum stays within 5 ms of
    the frames' real times ``k / fps``."""
    edges = np.round(np.arange(n_frames + 1) * (100.0 / fps)).astype(np.int64)   # cs
    return (np.maximum(np.diff(edges), 1) * 10).tolist()


# --- primitives: quads in a local frame, outward ------------------------------------------

def _orient(quads: np.ndarray, centre) -> np.ndarray:
    """Turn each quad ``(Q, 4, 3)`` so that its normal points away from ``centre``."""
    n = _normals(quads)
    flip = np.einsum("qi,qi->q", n, quads.mean(axis=1) - centre) < 0
    quads[flip] = quads[flip][:, ::-1]
    return quads


def _normals(q: np.ndarray) -> np.ndarray:
    a = q[..., 1, :] - q[..., 0, :]
    b = q[..., 2, :] - q[..., 0, :]
    c = q[..., 3, :] - q[..., 0, :]
    return np.cross(a, b) + np.cross(b, c)


def _box_quads(lo, hi) -> np.ndarray:
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    quads = []
    for ax in range(3):
        u, v = [k for k in range(3) if k != ax]
        for side in (lo[ax], hi[ax]):
            q = np.empty((4, 3))
            for j, (su, sv) in enumerate(((0, 0), (1, 0), (1, 1), (0, 1))):
                q[j, ax] = side
                q[j, u] = (lo[u], hi[u])[su]
                q[j, v] = (lo[v], hi[v])[sv]
            quads.append(q)
    return _orient(np.array(quads), 0.5 * (lo + hi))


def _cylinder_quads(radius, z0, z1, sides=SIDES, caps=True) -> np.ndarray:
    a = np.linspace(0, 2 * np.pi, sides + 1)
    ring = np.stack([np.cos(a), np.sin(a)], axis=1) * radius
    quads = []
    for i in range(sides):
        p0, p1 = ring[i], ring[i + 1]
        quads.append([[*p0, z0], [*p1, z0], [*p1, z1], [*p0, z1]])
    if caps:
        for z in (z0, z1):
            for i in range(sides):
                p0, p1 = ring[i], ring[i + 1]
                quads.append([[0, 0, z], [*p0, z], [*p1, z], [*p1, z]])
    return _orient(np.array(quads, dtype=float), np.array([0.0, 0.0, 0.5 * (z0 + z1)]))


def _object_quads(obj: dict):
    """The object's quads (its frame) and which of them are orientation marks."""
    s = np.asarray(obj["size"], dtype=float)
    if obj["shape"] == "mesh" and obj.get("mesh"):
        V = np.asarray(obj["mesh"]["vertices"], float).reshape(-1, 3)
        F = np.asarray(obj["mesh"]["faces"], int).reshape(-1, 3)
        q = V[F][:, [0, 1, 2, 2]]
        return _orient(q.copy(), V.mean(axis=0)), np.zeros(len(q), bool), False
    if obj["shape"] == "cylinder":
        r, L = s[0], s[1]
        body = _cylinder_quads(r, -L / 2, L / 2, sides=24)
        w = max(0.22 * r, 1e-4)
        # a stripe down the side at +x and a tick from the centre to +x on the top face
        stripe = _box_quads([r - 0.1 * w, -w / 2, -L / 2 * 1.002], [r + 0.15 * w, w / 2,
                                                                    L / 2 * 1.002])
        tick = _box_quads([0, -w / 2, L / 2], [r, w / 2, L / 2 + 0.25 * w])
        marks = np.concatenate([stripe, tick])
    else:
        body = _box_quads(-s[:3] / 2, s[:3] / 2)
        w = max(min(s[0], s[1]) * 0.12, 1e-4)
        marks = _box_quads([0, -w / 2, s[2] / 2], [s[0] / 2, w / 2, s[2] / 2 + 0.25 * w])
    quads = np.concatenate([body, marks])
    is_mark = np.r_[np.zeros(len(body), bool), np.ones(len(marks), bool)]
    return quads, is_mark, True


def _pose(a) -> np.ndarray:
    """Flat 3x4 rows ``(..., 12)`` -> ``(..., 4, 4)``."""
    a = np.asarray(a, dtype=float).reshape(-1, 3, 4)
    X = np.zeros((len(a), 4, 4))
    X[:, :3] = a
    X[:, 3, 3] = 1.0
    return X


def _apply(X, q):
    """Poses ``(F, 4, 4)`` applied to local quads ``(Q, 4, 3)`` -> ``(F, Q, 4, 3)``."""
    return np.einsum("fij,qkj->fqki", X[:, :3, :3], q) + X[:, None, None, :3, 3]


def _segment_quads(a, b, r, sides=SIDES):
    """Cylinders (no caps) from ``a`` to ``b`` ``(..., 3)`` of radius ``r`` ``(...)``:
    ``(..., sides, 4, 3)`` quads, outward."""
    u = b - a
    L = np.linalg.norm(u, axis=-1, keepdims=True)
    u = np.where(L > 1e-12, u / np.where(L > 1e-12, L, 1.0), [0.0, 0.0, 1.0])
    helper = np.where(np.abs(u[..., :1]) < 0.9, [1.0, 0.0, 0.0], [0.0, 1.0, 0.0])
    e1 = np.cross(u, helper)
    e1 /= np.linalg.norm(e1, axis=-1, keepdims=True)
    e2 = np.cross(u, e1)
    ang = np.linspace(0, 2 * np.pi, sides + 1)
    c, s = np.cos(ang), np.sin(ang)
    ring = (c[:, None] * e1[..., None, :] + s[:, None] * e2[..., None, :]) * r[..., None, None]
    bot = a[..., None, :] + ring
    top = b[..., None, :] + ring
    q = np.stack([bot[..., :-1, :], top[..., :-1, :], top[..., 1:, :], bot[..., 1:, :]],
                 axis=-2)
    # (ring_i, top_i, top_i+1, ring_i+1): outward for e1 x e2 = u
    return q


# --- camera --------------------------------------------------------------------------------

class _Camera:
    """A pinhole camera on a view direction, fitted to a bounding box like the viewer's
    presets: every corner inside the picture, above the timeline strip."""

    def __init__(self, bounds, view, width, height, bottom_px, top_px):
        b = np.asarray(bounds, dtype=float)
        lo, hi = b[:3], b[3:]
        c = 0.5 * (lo + hi)
        back = np.asarray(VIEWS[view], dtype=float)
        back /= np.linalg.norm(back)
        up = np.array([0.0, 0.0, 1.0])
        right = np.cross(-back, up)
        right /= np.linalg.norm(right)
        upv = np.cross(right, -back)
        tv = math.tan(math.radians(FOV_DEG) / 2)
        th = tv * width / height
        y_top = 1 - 2 * top_px / height
        y_bot = -1 + 2 * bottom_px / height
        corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                            for z in (lo[2], hi[2])]) - c
        x, y, z = corners @ right, corners @ upv, corners @ back
        dist = max(1e-3, float(np.max(z + np.abs(x) / (0.95 * th))),
                   float(np.max(np.where(y >= 0, z + y / (y_top * tv), z - y / (-y_bot * tv)))))
        dist *= 1.02
        self.eye = c + back * dist
        self.R = np.stack([right, upv, -back])          # rows: camera x, y, forward
        self.f = (height / 2) / tv
        self.cx, self.cy = width / 2, height / 2
        self.near = dist / 1000

    def project(self, P):
        """Points ``(..., 3)`` -> pixel x, y and depth (along the view) ``(...)``."""
        C = (P - self.eye) @ self.R.T
        z = np.maximum(C[..., 2], self.near)
        return self.cx + self.f * C[..., 0] / z, self.cy - self.f * C[..., 1] / z, C[..., 2]


# --- the renderer ----------------------------------------------------------------------------

class _Renderer:
    def __init__(self, plan: Plan, fps: float, size, view: str):
        from PIL import Image, ImageDraw, ImageFont  # noqa: F401 (Pillow: via matplotlib)

        self.Image, self.ImageDraw = Image, ImageDraw
        W, H = int(size[0]), int(size[1])
        if W < 64 or H < 48 or W > 4096 or H > 4096:
            raise InputError(f"expected an animation size from 64 x 48 to 4096 x 4096 pixels, "
                             f"got {W} x {H}", field="size")
        if view not in VIEWS:
            raise InputError(f"unknown view {view!r}: use one of {', '.join(VIEWS)}",
                             field="view")
        self.W, self.H = W - W % 2, H - H % 2            # even: yuv420p video
        self.S = 2                                   # drawn at twice the size, then halved
        d = viewer_data(plan, max_rate=max(float(fps), 1e-3))
        self.d = d
        self.t_shown = np.asarray(d["t"], dtype=float)
        self.times = frame_times(plan.t, fps)
        # frame k shows the last shown sample at or before its time
        self.index = np.clip(np.searchsorted(self.t_shown, self.times + 1e-9, side="right") - 1,
                             0, len(self.t_shown) - 1)
        n_r = len(d["robots"])
        self.lane_h = 7
        self.strip_h = 22 + self.lane_h * n_r + 8
        self.cam = _Camera(d["bounds"], view, W * self.S, H * self.S,
                           (self.strip_h + 8) * self.S, 34 * self.S)
        self.key = np.array([-1.5, -1.0, 3.0]) / np.linalg.norm([-1.5, -1.0, 3.0])
        M = len(self.t_shown)
        # the display data as arrays, once
        self.points = [np.asarray(rb["points"], float).reshape(M, -1, 3) for rb in d["robots"]]
        self.tools = [_pose(rb["tool"]) for rb in d["robots"]]
        self.object_poses = _pose(d["object_pose"])
        it = d.get("interference")
        self.witness = (np.asarray(it["witness"], float).reshape(M, 2, 3)
                        if it and it.get("witness") else None)
        self._static()
        self._strip = self._timeline_strip()
        self._background = self._floor_image()
        self._labels = self._labels_overlay()
        # the gripper's parts in the tool frame (per robot; the sizes do not change)
        self.grippers = []
        for rb in d["robots"]:
            gr = rb["gripper"]
            w, sp, th, fl = gr["width"], gr["span"], gr["thickness"], gr["finger"]
            parts = [(_box_quads([-w / 2, -sp / 2, -fl - th], [w / 2, sp / 2, -fl]), True)]
            for sgn in (-1, 1):
                yc = sgn * (sp / 2 - th / 2)
                parts.append((_box_quads([-0.35 * w, yc - th / 2, -fl],
                                         [0.35 * w, yc + th / 2, 0.0]), False))
            self.grippers.append(parts)

    # static parts: floor grid, obstacles, reference axes, base plates
    def _static(self):
        d = self.d
        b = np.asarray(d["bounds"], float)
        quads, colors = [], []
        for ob in d["obstacles"]:
            X = _pose(ob["pose"])
            if ob.get("mesh"):
                V = np.asarray(ob["mesh"]["vertices"], float).reshape(-1, 3)
                F = np.asarray(ob["mesh"]["faces"], int).reshape(-1, 3)
                q = _orient(V[F][:, [0, 1, 2, 2]].copy(), V.mean(axis=0))
            else:
                h = np.asarray(ob["half_extents"], float)
                q = _box_quads(-h, h)
            quads.append(_apply(X, q)[0])
            colors.append(np.tile(_rgb(OBSTACLE_COLOR), (len(q), 1)))
        radius = 0.5 * float(np.linalg.norm(b[3:] - b[:3]))
        L = max(0.05, radius * 0.25)
        r = L * 0.025
        for k in range(3):                                   # reference frame arrows
            lo, hi = -np.full(3, r), np.full(3, r)
            hi[k] = L
            quads.append(_box_quads(lo, hi))
            colors.append(np.tile(_rgb(AXIS_COLORS[k]), (6, 1)))
        self.axis_tips = [np.eye(3)[k] * L * 1.14 for k in range(3)]
        for rb in d["robots"]:
            X = _pose(rb["base"])
            q = _cylinder_quads(rb["base_radius"], -rb["base_height"], 0.0)
            quads.append(_apply(X, q)[0])
            colors.append(np.tile(_rgb(rb["color"]) * 0.55, (len(q), 1)))
        self.static_q = np.concatenate(quads) if quads else np.zeros((0, 4, 3))
        self.static_c = np.concatenate(colors) if colors else np.zeros((0, 3))
        # the floor: a grid around the cell
        fz = d["floor_z"] if d["floor_z"] is not None else b[2]
        c = 0.5 * (b[:3] + b[3:])
        half = math.ceil(radius * 2 * 10) / 10
        step = 0.05 if half <= 1.0 else 0.1 if half <= 2.5 else 0.5
        n = int(round(half / step))
        xs = c[0] + np.arange(-n, n + 1) * step
        ys = c[1] + np.arange(-n, n + 1) * step
        lines = [((x, ys[0], fz), (x, ys[-1], fz)) for x in xs]
        lines += [((xs[0], y, fz), (xs[-1], y, fz)) for y in ys]
        self.grid = np.array(lines, float)
        self.floor = np.array([[xs[0], ys[0], fz], [xs[-1], ys[0], fz], [xs[-1], ys[-1], fz],
                               [xs[0], ys[-1], fz]])
        self.obj_q, self.obj_mark, self.obj_closed = _object_quads(d["object"])

    def _shade(self, quads, colors, cull=True):
        """Projected polygons ``(Q, 4, 2)``, depths and shaded colours of world quads."""
        n = _normals(quads)
        nl = np.linalg.norm(n, axis=-1, keepdims=True)
        n = n / np.where(nl > 0, nl, 1.0)
        centre = quads.mean(axis=1)
        to_eye = self.cam.eye - centre
        facing = np.einsum("qi,qi->q", n, to_eye)
        keep = (facing > 0) if cull else np.ones(len(quads), bool)
        n = np.where((facing < 0)[:, None], -n, n)           # two-sided when not culled
        view = to_eye / np.linalg.norm(to_eye, axis=-1, keepdims=True)
        light = (0.38 + 0.5 * np.clip(n @ self.key, 0, None)
                 + 0.3 * np.clip(np.einsum("qi,qi->q", n, view), 0, None))
        col = np.clip(colors * light[:, None], 0, 255)
        x, y, z = self.cam.project(quads[keep])
        depth = z.mean(axis=1)
        return np.stack([x, y], axis=-1), depth, col[keep]

    def _floor_image(self):
        """The background, floor and grid (drawn once: the camera does not move)."""
        S = self.S
        img = self.Image.new("RGB", (self.W * S, self.H * S), BACKGROUND)
        g = self.ImageDraw.Draw(img)
        fx, fy, _ = self.cam.project(self.floor)
        g.polygon(list(zip(fx.tolist(), fy.tolist())), fill=(221, 226, 232))
        gx, gy, _ = self.cam.project(self.grid)
        for (x0, x1), (y0, y1) in zip(gx.tolist(), gy.tolist()):
            g.line([(x0, y0), (x1, y1)], fill=(190, 197, 205), width=S)
        return img

    def frame(self, k: int):
        d = self.d
        i = int(self.index[k])
        ImageDraw = self.ImageDraw
        S = self.S
        img = self._background.copy()
        g = ImageDraw.Draw(img)
        quads = [self.static_q]
        colors = [self.static_c]
        spheres = []
        red = _rgb(RED)
        for r, rb in enumerate(d["robots"]):
            P = self.points[r][i]
            status = rb["status"][i]
            coll = rb["collision"][i] if rb["collision"] is not None else 0
            collision_only = status == rb["collision_bit"] and rb["collision"] is not None \
                and coll != 0
            all_red = status != 0 and not collision_only
            base = _rgb(rb["color"])
            rad = np.asarray(rb["segment_radius"], float)
            ok = (np.linalg.norm(P[1:] - P[:-1], axis=1) > 1e-6) & (rad > 0)
            seg = _segment_quads(P[:-1][ok], P[1:][ok], rad[ok])       # (s, SIDES, 4, 3)
            link = np.asarray(rb["segment_link"])[ok]
            bad = np.array([all_red or (coll >> int(lk)) & 1 == 1 for lk in link], bool) \
                if len(link) else np.zeros(0, bool)
            quads.append(seg.reshape(-1, 4, 3))
            colors.append(np.repeat(np.where(bad[:, None], red, base), SIDES, axis=0))
            dark = base * 0.55
            for kk, p in enumerate(rb["joint_points"]):
                jr = rb["joint_radius"][kk]
                if jr > 0:
                    spheres.append((P[p], jr, red if all_red else dark))
            # gripper: palm and two fingers in the tool frame
            X = self.tools[r][i:i + 1]
            tool_red = all_red or (coll >> rb["tool_link"]) & 1 == 1
            for q, is_palm in self.grippers[r]:
                quads.append(_apply(X, q)[0])
                col = red if tool_red else dark if is_palm else base
                colors.append(np.tile(col, (len(q), 1)))
        oq = _apply(self.object_poses[i:i + 1], self.obj_q)[0]
        quads.append(oq)
        colors.append(np.where(self.obj_mark[:, None], _rgb(MARK_COLOR), _rgb(OBJECT_COLOR)))
        Q = np.concatenate(quads)
        C = np.concatenate(colors)
        poly, depth, col = self._shade(Q, C)
        # spheres as shaded discs (a dark rim, a lit middle towards the key light)
        items = [(float(dz), 0, j) for j, dz in enumerate(depth.tolist())]
        sph = []
        for c, r, colr in spheres:
            x, y, z = self.cam.project(c)
            rp = self.cam.f * r / max(float(z), self.cam.near)
            sph.append((float(x), float(y), rp, colr))
            items.append((float(z), 1, len(sph) - 1))
        items.sort(key=lambda it: -it[0])
        P2 = poly.reshape(len(poly), 8).tolist()
        C2 = [tuple(c) for c in col.astype(np.int64).tolist()]
        polygon = g.polygon
        for _, kind, j in items:
            if kind == 0:
                polygon(P2[j], fill=C2[j])
            else:
                x, y, rp, colr = sph[j]
                c0 = tuple(int(v) for v in np.clip(colr * 0.8, 0, 255))
                c1 = tuple(int(v) for v in np.clip(colr * 1.25 + 20, 0, 255))
                g.ellipse([x - rp, y - rp, x + rp, y + rp], fill=c0)
                g.ellipse([x - 0.6 * rp - 0.2 * rp, y - 0.6 * rp - 0.25 * rp,
                           x + 0.6 * rp - 0.2 * rp, y + 0.6 * rp - 0.25 * rp], fill=c1)
        mid = self._closest_line(g, i)
        img = img.reduce(S)
        img.paste(self._labels, (0, 0), self._labels)
        img.paste(self._strip, (0, self.H - self._strip.height))
        g = ImageDraw.Draw(img)
        self._caption(g, i, k, mid)
        self._cursor(g, k)
        return img

    def _closest_line(self, g, i):
        """The closest pair's line and end dots (drawn with the scene, anti-aliased)."""
        it, S = self.d.get("interference"), self.S
        if self.witness is None or not it["has_witness"][i]:
            return None
        x, y, _ = self.cam.project(self.witness[i])
        g.line([(float(x[0]), float(y[0])), (float(x[1]), float(y[1]))], fill=CLOSEST_COLOR,
               width=2 * S)
        for xx, yy in zip(x.tolist(), y.tolist()):
            g.ellipse([xx - 2.5 * S, yy - 2.5 * S, xx + 2.5 * S, yy + 2.5 * S],
                      fill=CLOSEST_COLOR)
        return float(x.mean()) / S, float(y.mean()) / S

    def _labels_overlay(self):
        """Title, robot legend and the reference frame's axis labels (they do not move):
        one transparent picture at the output size, pasted over every frame."""
        d = self.d
        img = self.Image.new("RGBA", (self.W, self.H), (0, 0, 0, 0))
        g = self.ImageDraw.Draw(img)
        font, small = _font(13), _font(10)
        for tip, name, color in zip(self.axis_tips, "xyz", AXIS_COLORS):
            x, y, _ = self.cam.project(tip)
            g.text((float(x) / self.S, float(y) / self.S), name, fill=color, font=font,
                   anchor="mm", stroke_width=2, stroke_fill=(255, 255, 255))
        g.text((10, 8), f"{d['title']}", fill=(29, 36, 48), font=font)
        y = 8
        for rb in d["robots"]:
            tw = g.textlength(rb["name"], font=small)
            x0 = self.W - 14 - tw
            g.rectangle([x0 - 14, y + 2, x0 - 4, y + 12], fill=rb["color"])
            g.text((x0, y), rb["name"], fill=(29, 36, 48), font=small)
            y += 15
        return img

    def _caption(self, g, i, k, mid):
        """The frame's time and phase, the closest pair's distance at its line."""
        d = self.d
        small = _font(11)
        phase = d["phases"][d["phase"][i]]
        g.text((10, 26), f"t = {self.times[k]:.2f} s   {PHASE_LABELS.get(phase, phase)}",
               fill=(29, 36, 48), font=small)
        if mid is not None:
            dm = d["interference"]["min_distance"][i]
            u = d["units"]
            g.text((mid[0] + 8, mid[1] - 14),
                   f"{'overlap ' if dm < 0 else ''}{abs(dm) / u['length_factor']:.2f} "
                   f"{u['length']}", fill=CLOSEST_COLOR, font=small, stroke_width=1,
                   stroke_fill=(255, 255, 255))

    def _timeline_strip(self):
        """The phases and per-robot violation lanes under the picture (drawn once)."""
        d = self.d
        Image, ImageDraw = self.Image, self.ImageDraw
        W, h = self.W, self.strip_h
        img = Image.new("RGB", (W, h), (250, 251, 252))
        g = ImageDraw.Draw(img)
        self.x0, self.x1 = 70, W - 10
        T0, T1 = float(self.t_shown[0]), float(self.t_shown[-1])
        span = max(T1 - T0, 1e-9)

        def xs(tt):
            return self.x0 + (np.asarray(tt, float) - T0) / span * (self.x1 - self.x0)

        self._xs = xs
        small = _font(10)
        ph = np.asarray(d["phase"])
        cuts = np.flatnonzero(np.diff(ph)) + 1
        starts = np.r_[0, cuts]
        ends = np.r_[cuts, len(ph)]
        g.text((4, 4), "phase", fill=(58, 67, 80), font=small)
        for a, b in zip(starts.tolist(), ends.tolist()):
            xa = float(xs(self.t_shown[a]))
            xb = float(xs(self.t_shown[min(b, len(ph) - 1)]))
            g.rectangle([xa, 3, max(xb, xa + 1), 15],
                        fill=PHASE_COLORS[ph[a] % len(PHASE_COLORS)])
            name = PHASE_LABELS.get(d["phases"][ph[a]], d["phases"][ph[a]])
            if g.textlength(name, font=small) < xb - xa - 4:
                g.text((0.5 * (xa + xb), 9), name, fill="white", font=small, anchor="mm")
        bits = d["status_bits"]
        for r, rb in enumerate(d["robots"]):
            y0 = 20 + r * self.lane_h
            g.text((4, y0 - 3), rb["name"][:11], fill=(58, 67, 80), font=_font(8))
            g.rectangle([self.x0, y0, self.x1, y0 + self.lane_h - 2], fill=(230, 233, 238))
            st = np.asarray(rb["status"])
            # each shown sample covers the time to half way to its neighbours; the kinds
            # set there share the lane's height (as in the viewer)
            xm = xs(self.t_shown)
            left = np.r_[xm[0], 0.5 * (xm[1:] + xm[:-1])]
            right = np.r_[0.5 * (xm[1:] + xm[:-1]), xm[-1]]
            for a in np.flatnonzero(st).tolist():
                kinds = [s for s in bits if st[a] & s["bit"]]
                hk = (self.lane_h - 1) / len(kinds)
                for j, s in enumerate(kinds):
                    g.rectangle([float(left[a]), y0 + j * hk, max(float(right[a]), float(left[a]) + 1),
                                 y0 + (j + 1) * hk - 1], fill=s["color"])
        return img

    def _cursor(self, g, k):
        x = float(self._xs(self.times[k]))
        y = self.H - self.strip_h
        g.line([(x, y + 1), (x, self.H - 2)], fill=(20, 30, 50), width=2)


@functools.lru_cache(maxsize=16)
def _font(px: int):
    from PIL import ImageFont

    # matplotlib's DejaVu Sans (wide coverage: dashes, primes, accented names); Pillow's
    # own default font as the fallback
    try:
        import matplotlib

        return ImageFont.truetype(str(Path(matplotlib.get_data_path()) / "fonts" / "ttf"
                                      / "DejaVuSans.ttf"), px)
    except (ImportError, OSError):
        return ImageFont.load_default()


def write_animation(plan: Plan, path, fps: float = 15.0, progress: bool = True,
                    size=(800, 600), view: str = "iso") -> Path:
    """Write an animation of the plan (``.gif`` with Pillow, ``.mp4`` with imageio-ffmpeg's
    ffmpeg): the viewer's scene, shaded, in real time (see the module notes).

    Parameters
    ----------
    plan : Plan
        The planned task.
    path : str or os.PathLike
        Output file; the suffix selects the format (``.gif`` or ``.mp4``).
    fps : float
        Frames per second (1/s), > 0: frame ``k`` shows the plan at ``t0 + k / fps``.
    progress : bool
        Show a progress bar (rich) while drawing and encoding.
    size : (2,) tuple of int
        Picture width and height (pixels).
    view : str
        Camera: ``"front"``, ``"side"``, ``"top"`` or ``"iso"`` (the viewer's presets,
        fitted to the cell's bounding box).

    Returns
    -------
    pathlib.Path
        ``path``. Written atomically.

    Raises
    ------
    InputError
        Unknown suffix, ``.mp4`` without ffmpeg, a bad ``fps``, ``size`` or ``view``.
    """
    path = Path(path)
    ext = path.suffix.lower()
    if ext not in (".gif", ".mp4"):
        raise InputError(f"unknown animation format {path.suffix!r}: use .gif or .mp4",
                         field="path")
    exe = ffmpeg_exe() if ext == ".mp4" else None      # raises InputError when missing
    frame_times(plan.t, fps)                           # checks fps before any work
    rend = _Renderer(plan, float(fps), size, view)
    n = len(rend.times)

    def frames():
        if not progress:
            for k in range(n):
                yield rend.frame(k)
            return
        from rich.progress import Progress

        with Progress(transient=True) as bar:
            task = bar.add_task(f"writing {path.name}", total=n)
            for k in range(n):
                yield rend.frame(k)
                bar.update(task, completed=k + 1)

    with atomic_path(path) as tmp:
        if ext == ".gif":
            _write_gif(tmp, frames(), gif_delays_ms(n, float(fps)))
        else:
            _write_mp4(tmp, frames(), float(fps), rend.W, rend.H, exe)
    return path


def _write_gif(path: Path, frames, delays):
    from PIL import Image

    pal = None
    out = []
    for img in frames:
        if pal is None:
            # one palette for the whole animation, from the first frame plus every
            # colour a later frame may add (status red, lanes, the closest pair)
            probe = Image.new("RGB", (img.width, img.height + 8))
            probe.paste(img, (0, 0))
            sw = Image.new("RGB", (img.width, 8), RED)
            probe.paste(sw, (0, img.height))
            pal = probe.quantize(colors=255, method=Image.Quantize.MEDIANCUT)
        out.append(img.quantize(palette=pal, dither=Image.Dither.NONE))
    out[0].save(path, format="GIF", save_all=True, append_images=out[1:], duration=delays,
                loop=0, optimize=False, disposal=1)


def _write_mp4(path: Path, frames, fps, W, H, exe):
    import imageio_ffmpeg

    w = imageio_ffmpeg.write_frames(str(path), (W, H), fps=fps, codec="libx264",
                                    pix_fmt_out="yuv420p", macro_block_size=2,
                                    output_params=["-preset", "veryfast", "-crf", "23"],
                                    ffmpeg_log_level="error")
    w.send(None)
    try:
        for img in frames:
            w.send(img.tobytes())
    finally:
        w.close()
