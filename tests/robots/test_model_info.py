"""`coopsim info MODEL` tables, shown in the model file's own units."""

from rich.console import Console

from coopsim.cli.info import model_tables, print_model_info
from coopsim.robots import load_model


def render(model):
    console = Console(record=True, width=200)
    print_model_info(model, console)
    return console.export_text()


def test_rhino_info_in_file_units():
    text = render(load_model("rhino_xr3"))
    for expected in ("Denavit-Hartenberg", "d (cm)", "alpha (deg)", "26.04", "22.86", "16.83",
                     "-90", "Joint limits", "60 deg/s", "6288", "17.47", "34.93", "12.80",
                     "inertia diag (kg cm^2)", "[69, 31, 69]", "ASSUMED", "ESTIMATED"):
        assert expected in text, expected


def test_puma_info_in_metres():
    m = load_model("puma560")
    text = render(m)
    assert "0.4318" in text and "0.15005" in text and "d (m)" in text
    assert "62.61" in text                       # waist gear ratio
    assert len(model_tables(m)) == 6   # DH, limits, links, drives, frames, notes


def test_info_shows_base_and_tool_frames_in_file_units():
    import io

    from rich.console import Console

    from coopsim.cli.info import print_model_info
    from coopsim.robots import load_model
    buf = io.StringIO()
    print_model_info(load_model("rhino_xr3"), Console(file=buf, width=200))
    text = buf.getvalue()
    assert "Base and tool frames ([R | p], p in cm)" in text
    assert "radius 2 cm" in text                      # the Rhino file's tool radius, in cm
