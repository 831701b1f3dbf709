"""``report.html``'s parts that need no browser: the page is self-contained, the design table
says what set each value, the view turns the parts as the assembly's placements do, and the
shipped viewer is the bundle of its committed source.

The whole sample's report in Chromium: :mod:`tests.test_report_browser` (marked proof).
"""

from __future__ import annotations

import math
import shutil
import subprocess
from dataclasses import replace
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest
from conftest import SAMPLE, SAMPLES

from rollerworm.export.glb import glb_bytes, write_glb
from rollerworm.export.mesh_part import MeshPart
from rollerworm.geometry.choices import KeySource
from rollerworm.geometry.design import SPLIT_KEYS, key_values
from rollerworm.geometry.params import load_params
from rollerworm.geometry.rules import resolve
from rollerworm.report.page import Picture, Section, Table, Verdict, View, report_html

ROOT = Path(__file__).resolve().parents[1]
# the only absolute URLs the inlined viewer may hold: XML namespace names, never fetched
NAMESPACES = {"http://www.w3.org/1999/xhtml", "http://www.w3.org/2000/svg"}


class _Links(HTMLParser):
    """Every attribute that can make a browser fetch, and the text of each script."""

    def __init__(self) -> None:
        super().__init__()
        self.links: list[tuple[str, str, str]] = []
        self.scripts: list[str] = []
        self._in_script = False

    def handle_starttag(self, tag, attrs):
        for name, value in attrs:
            if name in ("src", "href", "srcset", "poster", "data", "action", "formaction"):
                self.links.append((tag, name, value or ""))
        self._in_script = tag == "script"
        if self._in_script:
            self.scripts.append("")

    def handle_endtag(self, tag):
        if tag == "script":
            self._in_script = False

    def handle_data(self, data):
        if self._in_script:
            self.scripts[-1] += data


def fetchable_references(page: str) -> list[str]:
    """What in ``page`` a browser would fetch from outside it: attributes that are neither a
    ``data:`` URI nor an in-page anchor, CSS ``url(...)`` / ``@import`` of anything but data,
    and absolute URLs in scripts other than XML namespace names."""
    import re

    parser = _Links()
    parser.feed(page)
    bad = [
        f"<{tag} {name}={value[:60]}>"
        for tag, name, value in parser.links
        if not (value.startswith("data:") or value.startswith("#"))
    ]
    bad += [m for m in re.findall(r"url\(\s*['\"]?([^'\")]+)", page) if not m.startswith("data:")]
    bad += re.findall(r"@import[^;]+;", page)
    for script in parser.scripts:
        bad += [u for u in re.findall(r"https?://[^\s\"'`)<>]+", script) if u not in NAMESPACES]
    outside = re.sub(r"<script.*?</script>", "", page, flags=re.S)
    bad += re.findall(r"https?://[^\s\"'`)<>]+", outside)
    return bad


def _cube_glb() -> bytes:
    corners = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    faces = np.array(
        [[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
         [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]]
    )  # fmt: skip
    part = MeshPart("worm", "worm", (0.3, 0.4, 0.5), corners, faces)
    return glb_bytes([part], root="drive")


def _page(**view_settings) -> str:
    settings = {
        "root": "drive",
        "worm_rate": -1.0,
        "wheel_rate": 0.05,
        "kinds": {"worm": "worm"},
        "section": {"normal": [0, 1, 0], "min": 0.0, "max": 10.0, "default": 5.0},
        **view_settings,
    }
    png = (ROOT / "docs" / "tca-sample.png").read_bytes()
    sections = [
        Section(
            "one",
            "A <b> section",
            "It means </script> nothing.",
            verdict=(Verdict.FAIL, "fails"),
            tables=(Table("t", ("a", "b"), (("1.5", "x & y"),)),),
            pictures=(Picture(png, "a plot"),),
            notes=("a warning",),
        )
    ]
    return report_html("title", "subtitle", sections, View(_cube_glb(), settings, "caption"))


def test_the_page_refers_to_nothing_outside_itself():
    page = _page()
    assert fetchable_references(page) == []
    # the checker itself finds what it must refuse
    assert fetchable_references(page.replace("data:image/png", "https://example.com/x.png"))
    assert fetchable_references("<link rel=stylesheet href='style.css'>")
    assert fetchable_references("<style>a{background:url(http://x/y.png)}</style>")
    assert fetchable_references("<script>fetch('https://cdn.example/three.js')</script>")


def test_the_page_escapes_text_and_holds_its_scripts_whole():
    page = _page()
    parser = _Links()
    parser.feed(page)
    assert len(parser.scripts) == 3  # the model, the view's figures, the viewer
    assert "A &lt;b&gt; section" in page and "x &amp; y" in page
    assert "It means &lt;/script&gt; nothing." in page
    # the three.js licence travels with the bundle (MIT: the notice must be kept)
    assert "The MIT License" in parser.scripts[2] and "three.js authors" in parser.scripts[2]
    # the model decodes back to the GLB it was given
    import base64

    assert base64.b64decode(parser.scripts[0]) == _cube_glb()
    assert "class='badge fail'" in page


def test_a_table_row_must_be_as_long_as_its_header():
    with pytest.raises(ValueError, match="a row of 1 cells"):
        Table("t", ("a", "b"), (("only",),))


def test_write_glb_writes_the_bytes_it_returns(tmp_path):
    corners = np.eye(3)
    part = MeshPart("pin_01", "pin", (0.5, 0.5, 0.5), np.vstack([corners, [[0, 0, 0]]]),
                    np.array([[0, 1, 2], [0, 3, 1], [1, 3, 2], [0, 2, 3]]))  # fmt: skip
    data = write_glb(tmp_path / "a.glb", [part], root="drive")
    assert data == (tmp_path / "a.glb").read_bytes() == glb_bytes([part], root="drive")
    # the GLB header (glTF 2.0, section 4.4): magic, version 2, the file's whole length
    assert data[:4] == b"glTF"
    assert np.frombuffer(data[4:12], dtype="<u4").tolist() == [2, len(data)]


def test_the_design_table_says_what_set_each_value():
    params = load_params(SAMPLE, ["tip_clearance=1.2"])
    design = resolve(params)
    rows = {k.key: k for k in key_values(design)}
    assert rows["centre_distance"].source == KeySource.FILE
    assert rows["centre_distance"].value == design.a == 75.0
    assert rows["tip_clearance"].source == KeySource.FILE and rows["tip_clearance"].value == 1.2
    assert rows["worm_starts"].source == KeySource.DEFAULT
    # left unset: the rule's value, equal to the resolved design's
    assert rows["root_clearance"].source == KeySource.RULE
    assert rows["root_clearance"].value == pytest.approx(design.u_min - design.root_radius)
    assert rows["root_clearance"].value == pytest.approx(0.15 * design.R)
    assert rows["worm_length"].source == KeySource.RULE
    assert rows["worm_length"].value == design.worm_length
    assert rows["wheel_thickness"].value == pytest.approx(1.5 * design.R)
    assert rows["worm_tip_radius"].unit == "mm" and "r1 + R/2" in rows["worm_tip_radius"].meaning
    assert rows["hand"].value == "right"
    assert list(rows) == [f for f in params.__dataclass_fields__]


def test_the_design_table_marks_a_split_worms_keys_unused_in_a_single_worm():
    single = {k.key: k.source for k in key_values(resolve(load_params(SAMPLE)))}
    split = {k.key: k.source for k in key_values(resolve(load_params(SAMPLES / "split.toml")))}
    assert {k for k, s in single.items() if s == KeySource.UNUSED} == SPLIT_KEYS
    assert split["split_gap"] == KeySource.RULE
    assert KeySource.UNUSED not in split.values()


def test_the_design_table_names_a_catalogue_roller():
    design = resolve(load_params(SAMPLE, ["roller=CF6"]))  # IKO CF 6: D = 16 mm
    row = next(k for k in key_values(design) if k.key == "roller_radius")
    assert row.source == KeySource.CATALOGUE and row.value == design.R == 8.0


def test_the_views_turn_rates_reproduce_the_assembly_placements():
    from rollerworm.cad.model import DriveModel
    from rollerworm.pipelines.report import part_rates

    sample = resolve(load_params(SAMPLE))
    # the placements need the hand, the ratio and the centre distance alone
    for design in (sample, replace(sample, hand=-1), replace(sample, z1=2, z2=31)):
        model = DriveModel(design, None, None, 0.0)
        rates = part_rates(model)
        assert rates["worm"] == pytest.approx(-1.0)
        assert rates["wheel"] == pytest.approx(design.hand * design.z1 / design.z2)
        at0 = model.placements
        for phi in (0.3, -2.0, 5.5):
            at = replace(model, phi1=phi).placements
            for part in ("worm", "wheel"):
                turn = rates[part] * phi
                rz = np.eye(4)
                rz[:2, :2] = [[math.cos(turn), -math.sin(turn)], [math.sin(turn), math.cos(turn)]]
                np.testing.assert_allclose(at0[part] @ rz, at[part], atol=1e-12)


@pytest.mark.proof
def test_the_shipped_viewer_is_the_bundle_of_its_source(tmp_path):
    """``report/assets/viewer.js`` is what ``npm ci && npm run build`` makes of
    ``report/web`` (its package-lock.json pins three.js and esbuild): nobody edits the bundle
    by hand, and nobody forgets to rebuild it."""
    web = tmp_path / "web"
    shutil.copytree(ROOT / "report" / "web", web, ignore=shutil.ignore_patterns("node_modules"))
    npm = shutil.which("npm")
    assert npm is not None, "npm (Node.js) is needed to rebuild report/assets/viewer.js"
    subprocess.run([npm, "ci", "--no-audit", "--no-fund"], cwd=web, check=True)
    subprocess.run([npm, "run", "build"], cwd=web, check=True)
    built = (tmp_path / "assets" / "viewer.js").read_bytes()
    assert built == (ROOT / "report" / "assets" / "viewer.js").read_bytes()
    licence = (web / "node_modules" / "three" / "LICENSE").read_bytes()
    assert licence == (ROOT / "report" / "assets" / "three-LICENSE.txt").read_bytes()


def test_notebooks_show_a_design_and_a_tca_with_a_thumbnail(tmp_path):
    """IPython's own HTML formatter, given rollerworm's registration, renders a design and a
    tca result as their table and a PNG thumbnail of 288 x 192 pixels."""
    import base64
    import io
    import re

    from IPython.core.formatters import HTMLFormatter
    from PIL import Image

    import rollerworm

    formatter = HTMLFormatter()
    rollerworm.register_notebook_display(formatter)
    design = resolve(load_params(SAMPLE))
    result = rollerworm.tca(design, {"roller_radius": -0.005}, steps=12)
    for obj, text in ((design, "rollerworm design"), (result, "backlash")):
        shown = formatter(obj)
        assert text in shown and shown.startswith("<div")
        data = re.search(r"data:image/png;base64,([A-Za-z0-9+/=]+)", shown).group(1)
        picture = Image.open(io.BytesIO(base64.b64decode(data)))
        assert picture.size == (288, 192)
        # not blank: the parts' colours (design) or the curves (tca) are drawn
        pixels = np.asarray(picture.convert("RGB"), dtype=float)
        assert (np.abs(pixels - 255).sum(-1) > 30).mean() > 0.05
    assert formatter(object()) is None  # other objects: IPython's own display


@pytest.mark.proof
def test_a_report_of_an_interfering_assembly_fails_and_shows_its_tolerances(tmp_path, capsys):
    """Rollers 20 um oversize: the command exits 1 as ``check`` does, the page's check and tca
    sections say so, and the tolerance section shows the quantiles ``tolerance.json`` holds."""
    import json
    import re

    from rollerworm.cli import main

    out = tmp_path / "report"
    argv = ["report", str(SAMPLE), "--out", str(out), "--error", "roller_radius=0.02",
            "--tolerances", str(ROOT / "samples" / "tolerances-a75-z20.toml"), "--samples", "16",
            "--quiet"]  # fmt: skip
    assert main(argv) == 1
    assert "rollerworm report: FAIL" in capsys.readouterr().err
    page = (out / "report.html").read_text(encoding="utf-8")
    assert fetchable_references(page) == []

    def section(key: str) -> str:
        return re.search(rf"<section id='{key}'>(.*?)</section>", page, re.S).group(1)

    assert "badge fail'>fails" in section("check")
    assert "badge fail'>jams" in section("tca") and "roller_radius=0.02" in section("tca")
    doc = json.loads((out / "tolerance" / "tolerance.json").read_text(encoding="utf-8"))
    assert doc["samples"] == 16
    q = doc["quantiles_arcsec"]["backlash_min_arcsec"]
    shown = section("tolerance")
    assert f"<td>{q['50%']['value']:.4g} +- {q['50%']['sampling_error']:.2g}</td>" in shown
    # 16 samples leave no sampling error at 99 %, nor contributions: said, not made up
    assert q["99%"]["sampling_error"] is None and f">{q['99%']['value']:.4g}</td>" in shown
    assert "too few samples for the contributions" in shown
    assert (out / "tolerance" / "samples.csv").exists()


def test_the_report_draws_its_pictures_at_its_own_resolution():
    import io

    from PIL import Image

    from rollerworm.figures.canvas import DPI, new_figure, png_bytes, png_resolution

    def width(data: bytes) -> int:
        return Image.open(io.BytesIO(data)).size[0]

    fig = new_figure(4.0, 2.0)
    assert width(png_bytes(fig)) == 4 * DPI
    with png_resolution(90):
        assert width(png_bytes(fig)) == 360
        assert width(png_bytes(fig, dpi=50)) == 200  # a figure's own resolution wins
    assert width(png_bytes(fig)) == 4 * DPI
