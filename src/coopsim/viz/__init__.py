"""Graphic simulation: the self-contained 3D HTML viewer, plots and animation export.

- :func:`write_viewer` / :func:`viewer_data`: one HTML file (three.js, inlined) showing
  the plan; the script is built from ``viewer/`` (``make viewer``).
- :func:`plot_joints`, :func:`plot_object`: matplotlib figures (Agg).
- :func:`write_animation`: ``.gif`` / ``.mp4`` of a simple 3D rendering.
"""

# Imported on first use (PEP 562): the viewer does not load matplotlib, and a caller
# asking only for the ffmpeg check does not load the viewer.
_LAZY = {
    "display_indices": "coopsim.viz._data", "link_polylines": "coopsim.viz._data",
    "viewer_data": "coopsim.viz._data", "embed_json": "coopsim.viz._html",
    "viewer_html": "coopsim.viz._html", "write_viewer": "coopsim.viz._html",
    "write_animation": "coopsim.viz.animation", "phase_spans": "coopsim.viz.plots",
    "plot_joints": "coopsim.viz.plots", "plot_object": "coopsim.viz.plots",
}

__all__ = list(_LAZY)


def __getattr__(name):
    mod = _LAZY.get(name)
    if mod is None:
        raise AttributeError(f"module 'coopsim.viz' has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(mod), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__))
