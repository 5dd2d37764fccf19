"""The viewer in a real browser: headless Chromium screenshots and DOM dumps.

Skipped (with the reason shown) when Chromium is not installed; CI installs it.
The Chromium runs of a test start together so the test takes about one page load.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pytest
from matplotlib.colors import hex2color, rgb_to_hsv
from matplotlib.image import imread
from viz_plans import make_plan

from coopsim.status import Status
from coopsim.viz import viewer_data, write_viewer

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE1 = ROOT / "examples" / "paper_example1.yaml"
RED = "#e0162b"                           # the viewer's status colour
XSS = ("</script><script>document.documentElement.setAttribute('data-xss','1')</script>"
       "<img src=x onerror=\"document.documentElement.setAttribute('data-xss','2')\">")
WIDTH, HEIGHT = 1280, 800


def _chromium() -> str:
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if exe is None and Path("/usr/bin/chromium").exists():
        exe = "/usr/bin/chromium"
    if exe is None:
        if os.environ.get("CI"):   # .ci/run installs it: in CI a missing browser is a failure
            pytest.fail("chromium not installed although CI is set: .ci/run must install it")
        pytest.skip("chromium not installed (apt-get install chromium): browser test not run")
    return exe


def _flags(user_dir: str) -> list[str]:
    return ["--headless", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader",
            "--disable-quic", "--no-first-run", "--disable-background-networking",
            "--disable-component-update", "--disable-sync", f"--user-data-dir={user_dir}",
            f"--window-size={WIDTH},{HEIGHT}", "--virtual-time-budget=4000"]


def run_chromium(jobs: list[tuple[str, Path | None]], timeout: float = 120.0) -> list[str]:
    """Load each ``(url, screenshot_png or None)``; return each page's DOM after its scripts."""
    exe = _chromium()
    procs = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, (url, png) in enumerate(jobs):
            user_dir = Path(tmp) / f"profile{k}"           # a new empty profile per run
            user_dir.mkdir()
            extra = ["--dump-dom"] + ([f"--screenshot={png}"] if png is not None else [])
            procs.append(subprocess.Popen([exe, *_flags(str(user_dir)), *extra, url],
                                          stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                          text=True))
        outs = []
        for p, (url, png) in zip(procs, jobs):
            try:
                out, err = p.communicate(timeout=timeout)
            except subprocess.TimeoutExpired:
                p.kill()
                out, err = p.communicate()
                pytest.fail(f"chromium timed out on {url}")
            if png is not None:
                assert png.exists() and png.stat().st_size > 0, \
                    f"no screenshot of {url}: {err[-500:]}"
            outs.append(out)
    return outs


def _rgb(png: Path) -> np.ndarray:
    img = imread(png)[..., :3]
    assert img.shape == (HEIGHT, WIDTH, 3)
    return img.astype(float)


def _hsv(img: np.ndarray) -> np.ndarray:
    return rgb_to_hsv(np.clip(img, 0, 1))


def hue_mask(hsv: np.ndarray, color: str, tol_deg: float = 10.0) -> np.ndarray:
    """Pixels of ``color``'s hue (any lighting): saturated, not dark, hue within ``tol``."""
    h0 = rgb_to_hsv(np.array(hex2color(color)))[0]
    dh = np.abs((hsv[..., 0] - h0 + 0.5) % 1.0 - 0.5) * 360.0
    return (dh < tol_deg) & (hsv[..., 1] > 0.4) & (hsv[..., 2] > 0.15)


def n_colours(img: np.ndarray) -> int:
    q = np.rint(img * 255).astype(np.int64)
    return len(np.unique(q[..., 0] << 16 | q[..., 1] << 8 | q[..., 2]))


def _example_or_constructed_plan(rhino):
    """The paper's Example 1 planned by coopsim when available, else a constructed plan."""
    if EXAMPLE1.exists():
        try:
            from coopsim.fileio.task_file import load_task
            from coopsim.planning.planner import plan_task
        except ImportError:
            pass
        else:
            return plan_task(load_task(EXAMPLE1), interference=False, dynamics=False)
    return make_plan(rhino, 2, duration=4.0, rate=100.0)


def test_viewer_renders_and_robots_move(rhino, tmp_path):
    plan = _example_or_constructed_plan(rhino)
    # this test is about drawing: show every robot in its own colour (status is tested below)
    for r in plan.robots:
        r.status[:] = 0
    html = write_viewer(plan, tmp_path / "viewer.html")
    d = viewer_data(plan)
    M = d["n_shown"]
    # two frames far apart where the arms stand differently
    P = np.stack([np.array(r["points"]).reshape(M, -1, 3) for r in d["robots"]], axis=1)
    a, b = 0, int(np.argmax(np.abs(P - P[0]).max(axis=(1, 2, 3))))
    assert b > 0
    shots = [tmp_path / "a.png", tmp_path / "b.png"]
    doms = run_chromium([(f"{html.as_uri()}#frame={a}", shots[0]),
                         (f"{html.as_uri()}#frame={b}", shots[1])])
    for dom, k in zip(doms, (a, b)):
        assert re.search(rf'<body[^>]*data-frame="{k}"[^>]*data-ready="1"', dom), \
            "the viewer did not get ready at the frame from the URL"
    img_a, img_b = _rgb(shots[0]), _rgb(shots[1])
    hsv_a, hsv_b = _hsv(img_a), _hsv(img_b)
    for img, hsv in ((img_a, hsv_a), (img_b, hsv_b)):
        assert n_colours(img) > 1500, "the screenshot looks empty (no lit 3D scene)"
        for r in d["robots"]:
            # far more than the legend swatch (14 x 14 px) and the thin tool path
            assert hue_mask(hsv, r["color"]).sum() > 3000, f"{r['name']} ({r['color']}) not drawn"
    changed = np.abs(img_a - img_b).max(axis=-1) > 0.15
    for r in d["robots"]:
        robot = hue_mask(hsv_a, r["color"]) | hue_mask(hsv_b, r["color"])
        assert (changed & robot).sum() > 2000, f"{r['name']} did not move between frames {a}, {b}"


def test_status_in_red_and_names_are_text(rhino, tmp_path):
    plan = make_plan(rhino, 2, duration=4.0, rate=100.0, names=[XSS, "robot2"])
    plan.task_name = XSS
    plan.set_status(0, Status.JOINT_LIMIT, (plan.t > 1.0) & (plan.t < 2.0))
    html = write_viewer(plan, tmp_path / "viewer.html")
    d = viewer_data(plan)
    k_bad = int(np.flatnonzero(np.array(d["robots"][0]["status"]))[5])    # t = 1.2 s
    # a page script selects the frame through the hook (the URL asks for frame 0)
    hook = ("<script>(function poll(){const v=window.coopsimViewer;"
            "if(!v||!v.ready){setTimeout(poll,20);return;}"
            f"const got=v.setFrame({k_bad});"
            "document.body.setAttribute('data-hook',v.nFrames+':'+got+':'+v.frame);})();</script>")
    page = html.read_text(encoding="utf-8")
    html.write_text(page.replace("</body>", hook + "</body>"), encoding="utf-8")
    shot = tmp_path / "bad.png"
    dom, = run_chromium([(f"{html.as_uri()}#frame=0", shot)])

    # the page loaded, took the frame from the URL and injected nothing
    body = re.search(r"<body[^>]*>", dom).group(0)
    assert 'data-ready="1"' in body and f'data-frame="{k_bad}"' in body
    assert f'data-n-frames="{d["n_shown"]}"' in body
    assert f'data-hook="{d["n_shown"]}:{k_bad}:{k_bad}"' in body      # nFrames, setFrame()
    assert "data-error" not in body
    assert re.search(r"<html[^>]*data-xss", dom) is None, "a script from a robot name ran"
    assert "<img" not in dom
    escaped = XSS.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    assert f'class="robot-name">{escaped}</span>' in dom        # shown as literal text
    assert "showing 121 of 401 samples" in dom
    assert "phase: single operation" in dom           # t = 1.2 s: single is [1 s, 2 s)
    assert "JOINT_LIMIT" in dom                                  # the HUD names the bit

    hsv = _hsv(_rgb(shot))
    assert hue_mask(hsv, RED, tol_deg=8).sum() > 3000, "the flagged robot is not drawn in red"
    assert hue_mask(hsv, d["robots"][1]["color"]).sum() > 3000   # the other keeps its colour


def test_time_in_the_url_selects_the_nearest_displayed_sample(rhino, tmp_path):
    """``#t=SECONDS`` opens the viewer at the displayed sample nearest that time (the
    report gives times; ``#frame=N`` counts displayed samples)."""
    plan = make_plan(rhino, 2, duration=4.0, rate=100.0)
    html = write_viewer(plan, tmp_path / "viewer.html")
    t_shown = np.array(viewer_data(plan)["t"])
    want = 2.345
    k = int(np.argmin(np.abs(t_shown - want)))
    dom, = run_chromium([(f"{html.as_uri()}#t={want}", None)])
    body = re.search(r"<body[^>]*>", dom).group(0)
    assert 'data-ready="1"' in body and f'data-frame="{k}"' in body
    assert f"t = {t_shown[k]:.2f} s" in dom


# --- lanes, labels, fitted presets, the closest pair -----------------------------------------

RESULT_HOOK = """<script>(function poll(){const v=window.coopsimViewer;
if(!v||!v.ready){setTimeout(poll,20);return;}
const out={views:{}};
for(const p of ["front","side","top","iso"]){v.setView(p);out.views[p]=v.camera();}
v.setView("%(view)s");
out.frame=v.setFrame(%(frame)d);out.closest=v.closest();out.labels=v.axisLabels();
const lab=document.querySelector("#closest-label .dist");out.label=lab?lab.textContent:null;
const pre=document.createElement("pre");pre.id="result";pre.textContent=JSON.stringify(out);
document.body.appendChild(pre);})();</script>"""


def _cell_box(plan):
    """The cell's bounding box from the plan itself: every joint frame origin and tool
    point, the object's box corners along its path, the bases (m)."""
    pts = [r.frames[:, :, :3, 3].reshape(-1, 3) for r in plan.robots]
    pts += [(r.frames[:, -1] @ rp.model.X_tool)[:, :3, 3]
            for r, rp in zip(plan.robots, plan.workcell.robots)]
    h = np.asarray(plan.workcell.object.size, float) / 2
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * h
    pts.append((np.einsum("nij,kj->nki", plan.X_RP[:, :3, :3], corners)
                + plan.X_RP[:, None, :3, 3]).reshape(-1, 3))
    pts += [rp.X_RB[None, :3, 3] for rp in plan.workcell.robots]
    P = np.concatenate(pts)
    return P.min(axis=0), P.max(axis=0)


def _project(cam, pts):
    V = np.array(cam["view"]).reshape(4, 4).T            # three.js: column-major
    Pm = np.array(cam["projection"]).reshape(4, 4).T
    h = np.c_[pts, np.ones(len(pts))] @ (Pm @ V).T
    ndc = h[:, :3] / h[:, 3:]
    x = (ndc[:, 0] + 1) / 2 * cam["width"]
    y = (1 - ndc[:, 1]) / 2 * cam["height"]
    return x, y, h[:, 3]


def test_lanes_labels_presets_and_the_closest_pair(rhino, tmp_path):
    import html as html_mod
    import json

    from coopsim.interference import check_interference

    plan = make_plan(rhino, 3, duration=4.0, rate=50.0)
    inter = check_interference(plan, continuous=False)
    plan.set_status(0, Status.JOINT_LIMIT, (plan.t > 1.0) & (plan.t < 1.6))
    plan.set_status(1, Status.JOINT_SPEED_LIMIT, (plan.t > 2.0) & (plan.t < 2.4))
    page = write_viewer(plan, tmp_path / "viewer.html")
    d = viewer_data(plan)
    shown = np.asarray(d["sample_index"])
    k = int(np.argmin(inter.min_distance[shown]))          # the closest displayed sample
    hooked = tmp_path / "hooked.html"
    hooked.write_text(page.read_text(encoding="utf-8").replace(
        "</body>", RESULT_HOOK % {"view": "iso", "frame": k} + "</body>"), encoding="utf-8")
    shot = tmp_path / "iso.png"
    dom, dom_top = run_chromium([(f"{hooked.as_uri()}#view=iso", shot),
                                 (f"{page.as_uri()}#frame={k}&view=top", None)])
    assert re.search(r'<body[^>]*data-view="top"', dom_top), "#view=top not applied"
    assert re.search(rf'<body[^>]*data-frame="{k}"', dom_top)
    res = json.loads(html_mod.unescape(re.search(r'<pre id="result">(.*?)</pre>', dom,
                                                 re.S).group(1)))

    # one lane per robot, labelled with its name; phase names on the timeline
    lanes = re.findall(r'class="lane-row robot-lane" data-robot="(\d)">.*?'
                       r'class="lane-name">([^<]*)</span>', dom)
    assert lanes == [(str(i), f"robot{i + 1}") for i in range(3)]
    assert 'id="cell-lane"' in dom
    phases = re.findall(r'class="phase-seg" data-phase="([a-z]+)"[^>]*>([^<]*)</div>', dom)
    assert [p for p, _ in phases] == ["home", "single", "cooperation", "release"]
    assert [t for _, t in phases] == ["home", "single operation", "cooperation", "release"]
    # the legend names the kinds that occur, each with its colour
    kinds = dict((s["name"], s["color"]) for s in d["status_bits"])
    for name in ("JOINT_LIMIT", "JOINT_SPEED_LIMIT"):
        m = re.search(rf'data-kind="{name}"><span class="swatch" style="background:\s*'
                      r'(#[0-9a-f]{6}|rgb\([^)]*\))', dom)
        assert m, name
        c = m.group(1)
        if c.startswith("rgb"):
            c = "#" + "".join(f"{int(v):02x}" for v in re.findall(r"\d+", c))
        assert c == kinds[name]
    assert 'data-kind="TORQUE_LIMIT"' not in dom          # only what occurs
    # labelled axes: the reference frame and the object frame
    assert [lb["text"] for lb in res["labels"]] == ["x", "y", "z", "x\u2032", "y\u2032",
                                                    "z\u2032"]
    ref = np.array([lb["position"] for lb in res["labels"][:3]])
    L = np.linalg.norm(ref, axis=1)
    np.testing.assert_allclose(ref / L[:, None], np.eye(3), atol=1e-9)

    # every preset fits the cell's bounding box: its corners on screen, above the controls
    lo, hi = _cell_box(plan)
    b = np.array(d["bounds"])
    assert np.all(b[:3] <= lo + 1e-4) and np.all(b[3:] >= hi - 1e-4)
    corners = np.array([[x, y, z] for x in b[[0, 3]] for y in b[[1, 4]] for z in b[[2, 5]]])
    for name, cam in res["views"].items():
        x, y, w = _project(cam, corners)
        assert np.all(w > 0), name
        assert np.all((x >= 0) & (x <= cam["width"])), (name, x)
        assert np.all((y >= 0) & (y <= cam["panelTop"])), (name, y, cam["panelTop"])
        assert max(np.ptp(x) / cam["width"], np.ptp(y) / cam["panelTop"]) > 0.5, name

    # the closest pair's line runs between the witness points; its label is the distance
    cl = res["closest"]
    W = inter.witness[shown[k]]
    np.testing.assert_allclose(cl["a"], W[0], atol=2e-6)
    np.testing.assert_allclose(cl["b"], W[1], atol=2e-6)
    want = f"{inter.min_distance[shown[k]] * 100:.2f} cm"
    assert res["label"] == want == cl["text"]
    assert list(cl["pair"]) == list(inter.pair_names[inter.pair[shown[k]]])
    # and it is drawn: the line's colour near the projection of its middle
    hsv = _hsv(_rgb(shot))
    assert hue_mask(hsv, "#c2008a", tol_deg=8).sum() > 10


OBJECT_HOOK = """<script>(function poll(){const v=window.coopsimViewer;
if(!v||!v.ready){setTimeout(poll,20);return;}
const out={px:[]};const c=document.querySelector("#object-lane canvas");
const g=c.getContext("2d");const M=v.nFrames;const w=c.width;out.width=w;
for(let i=0;i<M;i++){const x=Math.round(M>1?i/(M-1)*(w-1):0);
const d=g.getImageData(x,Math.floor(c.height/2),1,1).data;out.px.push([d[0],d[1],d[2]]);}
v.setFrame(%(frame)d);const s=document.getElementById("hud-object-status");
out.hud=s?s.textContent:null;
const pre=document.createElement("pre");pre.id="result";pre.textContent=JSON.stringify(out);
document.body.appendChild(pre);})();</script>"""


def test_the_objects_lane_shows_what_it_touches_by_kind(rhino, tmp_path):
    """The bar touches the floor, then an obstacle, then robot1 (object_plans.py): its
    lane is coloured by kind at those times and background elsewhere, the legend names
    the three kinds in their colours, and the HUD says what it touches."""
    import html as html_mod
    import json

    from object_plans import SPANS, object_plan

    from coopsim.interference import check_interference

    plan = object_plan(rhino)
    check_interference(plan, continuous=False)
    page = write_viewer(plan, tmp_path / "viewer.html")
    d = viewer_data(plan)
    t = np.asarray(d["t"])
    k_floor = int(np.argmin(np.abs(t - 0.6)))
    hooked = tmp_path / "hooked.html"
    hooked.write_text(page.read_text(encoding="utf-8").replace(
        "</body>", OBJECT_HOOK % {"frame": k_floor} + "</body>"), encoding="utf-8")
    (dom,) = run_chromium([(hooked.as_uri(), None)])
    res = json.loads(html_mod.unescape(re.search(r'<pre id="result">(.*?)</pre>', dom,
                                                 re.S).group(1)))
    assert re.search(r'id="object-lane">.*?class="lane-name">bar</span>', dom)
    colours = {"floor": "#2f9e44", "obstacle": "#1f77b4", "robot": "#8f0030"}
    for kind, c in colours.items():
        m = re.search(rf'data-kind="object-{kind}"><span class="swatch" style="background:'
                      r'\s*(#[0-9a-f]{6}|rgb\([^)]*\))', dom)
        assert m, kind
        got = m.group(1)
        if got.startswith("rgb"):
            got = "#" + "".join(f"{int(v):02x}" for v in re.findall(r"\d+", got))
        assert got == c
    px = np.array(res["px"])
    assert len(px) == len(t)

    def rgb(hexc):
        return np.array([int(hexc[i:i + 2], 16) for i in (1, 3, 5)])
    dt = t[1] - t[0]
    for kind, (lo, hi) in SPANS.items():
        inside = (t > lo + 2 * dt) & (t < hi - 2 * dt)
        assert inside.sum() >= 5
        assert np.all(np.abs(px[inside] - rgb(colours[kind])).max(axis=1) <= 2), kind
    outside = np.ones(len(t), bool)
    for lo, hi in SPANS.values():
        outside &= (t < lo - 2 * dt) | (t > hi + 2 * dt)
    assert np.all(np.abs(px[outside] - rgb("#e6e9ee")).max(axis=1) <= 2)
    assert res["hud"] == "bar: touches floor"
