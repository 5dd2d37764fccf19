"""The self-contained HTML viewer: bundled three.js script + the plan's display data.

The page needs no network and no server: the script (``assets/viewer.bundle.js``, built
from ``viewer/`` with ``make viewer``) and the data are inlined. The data sits in a
``<script type="application/json">`` element with ``<``, ``>``, ``&``, U+2028 and U+2029
escaped, so no name from a task file can end the element; the page puts every text into
the DOM with ``textContent``.
"""

from __future__ import annotations

import html
import json
import re
from importlib import resources
from pathlib import Path

from coopsim.planning.plan import Plan
from coopsim.viz._data import viewer_data
from coopsim.viz._io import write_text_atomic
from coopsim.viz._object_lane import object_lane_data

PACKAGE = "coopsim.viz"
BUNDLE_NAME = "viewer.bundle.js"
TEMPLATE_NAME = "template.html"

_JSON_ESCAPES = {"<": "\\u003c", ">": "\\u003e", "&": "\\u0026",
                 "\u2028": "\\u2028", "\u2029": "\\u2029"}
_JSON_ESCAPE_RE = re.compile("[<>&\u2028\u2029]")
_SLOT_RE = re.compile(r"\{\{(TITLE|DATA|BUNDLE)\}\}")
_SCRIPT_END_RE = re.compile(r"</script|<!--", re.IGNORECASE)


def embed_json(data) -> str:
    """``data`` as compact JSON that is safe inside a ``<script>`` element.

    ``<``, ``>``, ``&``, U+2028 and U+2029 become ``\\uXXXX`` escapes (they can only
    occur inside JSON strings, where the escape means the same character), so the text
    never contains ``</script>`` or ``<!--``. Non-finite numbers are rejected.
    """
    text = json.dumps(data, separators=(",", ":"), ensure_ascii=False, allow_nan=False)
    return _JSON_ESCAPE_RE.sub(lambda m: _JSON_ESCAPES[m.group(0)], text)


def read_asset(name: str) -> str:
    """Text of a packaged asset of :mod:`coopsim.viz` (UTF-8)."""
    return resources.files(PACKAGE).joinpath("assets", name).read_text(encoding="utf-8")


def viewer_bundle() -> str:
    """The committed viewer script; refuses one that could end its ``<script>`` element."""
    js = read_asset(BUNDLE_NAME)
    bad = _SCRIPT_END_RE.search(js)
    if bad:
        raise RuntimeError(f"{BUNDLE_NAME} contains {bad.group(0)!r} at offset {bad.start()}: "
                           "it cannot be inlined in a <script> element")
    return js


def viewer_html(plan: Plan, max_rate: float = 30.0, title: str | None = None) -> str:
    """The viewer page of ``plan`` as one HTML string (see :func:`write_viewer`)."""
    data = viewer_data(plan, max_rate=max_rate, title=title)
    # the object's own lane: its collisions with the floor, obstacles, robots per kind
    data["object_lane"] = object_lane_data(plan, data["sample_index"])
    title_html = html.escape(data["title"], quote=True).replace("\u2028", "&#8232;") \
        .replace("\u2029", "&#8233;")
    slots = {"TITLE": title_html, "DATA": embed_json(data),
             "BUNDLE": viewer_bundle()}
    # one pass, so text from the data can never be taken for another slot
    return _SLOT_RE.sub(lambda m: slots[m.group(1)], read_asset(TEMPLATE_NAME))


def write_viewer(plan: Plan, path, max_rate: float = 30.0, title: str | None = None) -> Path:
    """Write the plan's 3D viewer: one self-contained HTML file.

    Opens from the file system with no network: three.js viewer script and the plan's
    display data (:func:`coopsim.viz.viewer_data`, at most ``max_rate`` samples/s) are
    inlined. Written atomically (temporary file in the same folder, then ``os.replace``).
    URL ``#frame=N`` selects a shown sample; ``window.coopsimViewer`` has ``setFrame(i)``,
    ``nFrames`` and ``ready``.

    Parameters
    ----------
    plan : Plan
        The planned task.
    path : str or os.PathLike
        Output file (``.html``).
    max_rate : float
        Most samples per second shown (1/s).
    title : str, optional
        Page title; defaults to the task name.

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    return write_text_atomic(path, viewer_html(plan, max_rate=max_rate, title=title))
