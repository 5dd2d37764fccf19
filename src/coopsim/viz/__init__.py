"""Graphic simulation: the self-contained 3D HTML viewer, plots and animation export.

- :func:`write_viewer` / :func:`viewer_data`: one HTML file (three.js, inlined) showing
  the plan; the script is built from ``viewer/`` (``make viewer``).
- :func:`plot_joints`, :func:`plot_object`: matplotlib figures (Agg).
- :func:`write_animation`: ``.gif`` / ``.mp4`` of a simple 3D rendering.
"""

from coopsim.viz._data import display_indices, link_polylines, viewer_data
from coopsim.viz._html import embed_json, viewer_html, write_viewer
from coopsim.viz.animation import write_animation
from coopsim.viz.plots import phase_spans, plot_joints, plot_object

__all__ = ["display_indices", "link_polylines", "viewer_data", "embed_json", "viewer_html",
           "write_viewer", "write_animation", "phase_spans", "plot_joints", "plot_object"]
