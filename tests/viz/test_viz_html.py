"""The self-contained HTML page: embedded data, escaping, size, atomic writes."""

from __future__ import annotations

import json
import os
import re
from html.parser import HTMLParser

import numpy as np
import pytest
from viz_plans import make_plan

from coopsim.errors import InputError
from coopsim.viz import embed_json, viewer_data, viewer_html, write_viewer
from coopsim.viz._html import viewer_bundle

EVIL = ("</script><script>window.__pwned = 1; alert(1)</script>"
        "<img src=x onerror=\"window.__pwned = 2\"> & \u2028 \u2029 <!-- {{BUNDLE}}")


class _Scripts(HTMLParser):
    """Collects <script> elements and the <title> text the way a browser tokenizes them."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.scripts, self.title, self._in, self._attrs = [], "", None, None

    def handle_starttag(self, tag, attrs):
        if tag in ("script", "title"):
            self._in, self._attrs = tag, dict(attrs)
            if tag == "script":
                self.scripts.append([self._attrs, ""])
        if tag == "img":
            raise AssertionError("an <img> element was injected")

    def handle_endtag(self, tag):
        self._in = None

    def handle_data(self, data):
        if self._in == "script":
            self.scripts[-1][1] += data
        elif self._in == "title":
            self.title += data


def parse(page: str) -> _Scripts:
    p = _Scripts()
    p.feed(page)
    p.close()
    return p


def embedded_data(page: str) -> dict:
    """The JSON of the page's data element, read as a browser's tokenizer would."""
    scripts = parse(page).scripts
    data = [s for a, s in scripts if a.get("type") == "application/json"]
    assert len(data) == 1
    return json.loads(data[0])


def test_page_embeds_the_viewer_data(plan2, tmp_path):
    out = write_viewer(plan2, tmp_path / "viewer.html")
    page = out.read_text(encoding="utf-8")
    from coopsim.viz._object_lane import object_lane_data
    want = viewer_data(plan2)
    want["object_lane"] = object_lane_data(plan2, want["sample_index"])   # None: no check
    assert want["object_lane"] is None
    assert embedded_data(page) == want
    scripts = parse(page).scripts
    assert len(scripts) == 2                                  # the data and the bundle
    assert scripts[1][1] == viewer_bundle()                   # the bundle, unchanged
    assert not re.search(r"<(script|link|img)[^>]+(src|href)=", page)   # nothing to fetch
    assert re.search(r"https?://", scripts[0][1]) is None


def test_one_entry_per_shown_sample(rhino, tmp_path):
    plan = make_plan(rhino, 2, duration=2.0, rate=500.0)          # 1001 samples
    d = embedded_data(viewer_html(plan, max_rate=10.0))
    assert d["n_samples"] == 1001 and d["n_shown"] == 21
    assert len(d["t"]) == len(d["phase"]) == 21
    np.testing.assert_allclose(d["t"], np.linspace(0, 2, 21), atol=1e-9)
    for r in d["robots"]:
        assert len(r["status"]) == 21 and len(r["tool"]) == 21 * 12


def test_names_are_escaped(rhino):
    plan = make_plan(rhino, 2, names=[EVIL, "robot2"])
    plan.task_name = EVIL
    page = viewer_html(plan)
    # only the page's own two closing tags: the name cannot end the data element
    assert len(re.findall(r"</script", page, re.IGNORECASE)) == 2
    assert "\u2028" not in page and "\u2029" not in page and "<!--" not in page
    assert "\\u003c/script\\u003e\\u003cscript\\u003ewindow.__pwned" in page
    p = parse(page)                                           # no <img> injected
    assert len(p.scripts) == 2
    assert p.title == EVIL + " — coopsim"                     # <title> holds the literal text
    d = embedded_data(page)
    assert d["robots"][0]["name"] == EVIL and d["task"] == EVIL
    # the {{BUNDLE}} in the name was not replaced by the script
    assert page.count(viewer_bundle()) == 1


def test_embed_json_escapes_and_round_trips():
    value = {"a": "<b>&</b>\u2028\u2029", "n": [1.5, -2]}
    text = embed_json(value)
    assert not set("<>&\u2028\u2029") & set(text)
    assert json.loads(text) == value
    with pytest.raises(ValueError, match="Out of range float values"):
        embed_json({"x": float("nan")})


def test_three_robots_ten_seconds_under_two_megabytes(rhino, tmp_path):
    plan = make_plan(rhino, 3, duration=10.0, rate=1000.0)       # 10001 samples
    out = write_viewer(plan, tmp_path / "v.html", max_rate=30.0)
    size = out.stat().st_size
    assert size < 2 * 1024 * 1024, f"viewer of a 10 s, 3-robot plan is {size} bytes"
    d = embedded_data(out.read_text(encoding="utf-8"))
    assert d["n_shown"] == 301 and d["n_samples"] == 10001 and len(d["robots"]) == 3


def test_write_is_atomic_and_replaces(plan2, tmp_path):
    target = tmp_path / "sub" / "viewer.html"
    write_viewer(plan2, target)
    first = target.read_bytes()
    write_viewer(plan2, target, title="second")
    assert target.read_bytes() != first
    assert sorted(os.listdir(target.parent)) == ["viewer.html"]      # no temporary left
    mode = target.stat().st_mode & 0o777
    assert mode & 0o044, f"viewer written with private mode {oct(mode)}"
    # bad input: nothing written, the old file untouched
    before = target.read_bytes()
    with pytest.raises(InputError, match="max_rate"):
        write_viewer(plan2, target, max_rate=0.0)
    assert target.read_bytes() == before
    assert sorted(os.listdir(target.parent)) == ["viewer.html"]


def test_bundle_keeps_three_licence():
    js = viewer_bundle()
    assert "@license" in js and "Three.js Authors" in js and "SPDX-License-Identifier: MIT" in js
    assert js.startswith("(()=>{") or js.startswith('"use strict";(()=>{')   # an IIFE
