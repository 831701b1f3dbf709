"""The sample's ``report.html`` in a real browser: Debian's Chromium, headless, driven by
Playwright for Python pointed at the system browser (``.ci/run`` installs the ``chromium``
package; Playwright downloads nothing).

The page is opened from the file system with every request logged: the log must hold the
page alone. The 3D canvas must show each part in its colour (pixels counted in a screenshot of
the canvas), the worm-angle slider must move the worm (two screenshots differ where the worm
is), the section must cut the worm, and the console must stay free of errors. A screenshot of
every section goes into ``ROLLERWORM_SCREENSHOTS`` (default: the test's temporary folder);
``docs/images/report-*.png`` are made this way (``scripts/report_screenshots.sh``).
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import numpy as np
import pytest
from conftest import SAMPLE
from PIL import Image
from test_report import fetchable_references

from rollerworm.cad.colours import COLOURS
from rollerworm.geometry.params import load_params
from rollerworm.pipelines.report import PART_KINDS, write_report

pytestmark = pytest.mark.proof

CHROMIUM = "/usr/bin/chromium"
# headless software WebGL (SwiftShader), and none of Chromium's own background connections
CHROMIUM_ARGS = [
    "--headless=new",
    "--no-sandbox",
    "--disable-gpu",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--disable-quic",
]
SECTIONS = ("view", "design", "limits", "check", "meshing", "tca", "load", "stiffness")
# sRGB of the part kinds the canvas must show, shaded by the lights (pins are grey: no hue)
KINDS = {kind: COLOURS[kind] for kind in ("worm", "disk", "roller")}


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    run = write_report(load_params(SAMPLE), out, SAMPLE.name, torque_nm=50.0, speed_rpm=30.0)
    return run


@pytest.fixture(scope="module")
def shots(tmp_path_factory) -> Path:
    where = os.environ.get("ROLLERWORM_SCREENSHOTS")
    folder = Path(where) if where else tmp_path_factory.mktemp("screenshots")
    folder.mkdir(parents=True, exist_ok=True)
    return folder


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    assert shutil.which(CHROMIUM), "Debian's chromium package is needed (.ci/run installs it)"
    with sync_playwright() as p:
        chromium = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        yield chromium
        chromium.close()


@pytest.fixture(scope="module")
def opened(browser, report):
    """The page, loaded, with its console messages and its request log."""
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    log: dict[str, list[str]] = {"errors": [], "requests": []}
    page.on("console", lambda m: log["errors"].append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: log["errors"].append(str(e)))
    page.on("request", lambda r: log["requests"].append(r.url))
    page.goto(report.path.as_uri())
    page.wait_for_function("document.body.dataset.viewReady !== undefined", timeout=120_000)
    yield page, log
    page.close()


def _canvas(page, path: Path) -> np.ndarray:
    """A screenshot of the 3D canvas alone (into ``canvas/`` beside the sections'), RGB 0..1."""
    path = path.parent / "canvas" / path.name
    path.parent.mkdir(exist_ok=True)
    page.locator("#rw-canvas canvas").screenshot(path=str(path))
    return np.asarray(Image.open(path).convert("RGB"), dtype=float) / 255


def _kind_masks(rgb: np.ndarray) -> dict[str, np.ndarray]:
    """Pixels of each part kind: the kind whose colour direction (chromaticity) is nearest,
    among pixels that are not the white background."""
    lit = rgb.sum(-1)
    chroma = rgb / np.maximum(lit, 1e-9)[..., None]
    names = list(KINDS)
    refs = np.array([np.array(c) / sum(c) for c in KINDS.values()])
    d = np.linalg.norm(chroma[..., None, :] - refs, axis=-1)
    nearest = d.argmin(-1)
    part = (lit < 2.85) & (d.min(-1) < 0.03)
    return {n: part & (nearest == k) for k, n in enumerate(names)}


def test_the_page_loads_offline_with_no_request_and_no_console_error(opened, report):
    page, log = opened
    assert page.evaluate("document.body.dataset.viewReady") == "yes"  # WebGL drew the model
    # headless Chromium draws with SwiftShader, which the viewer recognises (no antialiasing)
    assert page.evaluate("document.body.dataset.renderer") == "software"
    assert log["requests"] == [report.path.as_uri()]  # the page itself, nothing else
    assert log["errors"] == []
    assert fetchable_references(report.path.read_text(encoding="utf-8")) == []


def test_every_section_is_there_and_screenshotted(opened, shots):
    page, _ = opened
    # the sticky bar of section links would cover the top of each section's screenshot
    page.add_style_tag(content="nav{position:static}")
    for key in SECTIONS:
        section = page.locator(f"section#{key}")
        assert section.count() == 1, key
        section.screenshot(path=str(shots / f"report-{key}.png"))
        print(f"screenshot: {shots / f'report-{key}.png'}")
    page.screenshot(path=str(shots / "report-page.png"))
    # every picture decoded (a broken data URI has no natural width)
    widths = page.eval_on_selector_all("img", "imgs => imgs.map(i => i.naturalWidth)")
    assert len(widths) == 5 and min(widths) > 100  # meshing 2, tca, load, stiffness


def test_the_canvas_shows_each_part_in_its_colour(opened, shots):
    page, _ = opened
    rgb = _canvas(page, shots / "canvas-all.png")
    counts = {k: int(m.sum()) for k, m in _kind_masks(rgb).items()}
    print(f"pixels by part kind of {rgb.shape[0] * rgb.shape[1]}: {counts}")
    for kind, count in counts.items():
        assert count > 0.003 * rgb.shape[0] * rgb.shape[1], (kind, counts)
    # the rollers' checkbox hides them: their colour leaves the canvas
    box = page.locator("input[data-kind='roller']")
    box.uncheck()
    hidden = {
        k: int(m.sum()) for k, m in _kind_masks(_canvas(page, shots / "no-rollers.png")).items()
    }
    box.check()
    assert hidden["roller"] < 0.02 * counts["roller"], hidden
    assert set(PART_KINDS) >= {"worm", "disk", "roller"}


def test_the_slider_turns_the_worm(opened, shots):
    page, _ = opened
    others = [k for k in PART_KINDS if k != "worm"]
    for kind in others:
        page.locator(f"input[data-kind='{kind}']").uncheck()
    try:
        alone = _canvas(page, shots / "worm-0.png")
        page.locator("#rw-angle").fill("90")
        turned = _canvas(page, shots / "worm-90.png")
        page.locator("#rw-angle").fill("0")
        back = _canvas(page, shots / "worm-0-again.png")
    finally:
        for kind in others:
            page.locator(f"input[data-kind='{kind}']").check()
    worm = alone.sum(-1) < 2.85
    changed = np.abs(turned - alone).sum(-1) > 0.1
    print(f"worm pixels {worm.sum()}, changed by the turn {changed.sum()}")
    assert changed.sum() > 0.05 * worm.sum()  # the thread moved
    assert (changed & ~worm & (turned.sum(-1) >= 2.85)).sum() < 0.01 * changed.sum()
    assert changed[worm].mean() > 0.05  # where the worm is
    np.testing.assert_allclose(back, alone, atol=2 / 255)  # turning back restores it
    assert page.locator("#rw-angle-value").inner_text() == "0.0 deg"


def test_the_section_faces_the_cut_and_shows_the_rollers_in_the_grooves(opened, shots):
    """Switching the section on turns the camera to look along the plane's normal at the cut;
    from there the uncut worm hides the rollers, the cut one shows them in its grooves; Home
    and switching it off give the first picture back."""
    page, _ = opened
    whole = _canvas(page, shots / "section-off.png")
    offset = float(page.locator("#rw-section-offset").input_value())
    page.locator("#rw-section").check()
    try:
        cut = _canvas(page, shots / "section-on.png")
        page.locator("#view").screenshot(path=str(shots / "report-section.png"))
        # the same camera, the plane off: what the cut took away
        page.evaluate(f"window.rollerworm.setSection(false, {offset})")
        uncut = _canvas(page, shots / "section-facing-uncut.png")
        page.evaluate(f"window.rollerworm.setSection(true, {offset})")
    finally:
        page.locator("#rw-section").uncheck()
        page.locator("#rw-home").click()
    before, after = _kind_masks(uncut), _kind_masks(cut)
    print(
        f"facing the cut: worm pixels {before['worm'].sum()} -> {after['worm'].sum()}, "
        f"roller pixels {before['roller'].sum()} -> {after['roller'].sum()}"
    )
    assert before["worm"].mean() > 0.05  # the camera looks at the worm, close up
    assert after["worm"].sum() < 0.9 * before["worm"].sum()  # the part nearer its axis is gone
    # where the uncut worm was, the rollers in its grooves appear
    assert (after["roller"] & before["worm"]).sum() > 0.05 * before["worm"].sum()
    assert (before["roller"] & before["worm"]).sum() == 0
    np.testing.assert_allclose(_canvas(page, shots / "section-home.png"), whole, atol=2 / 255)


def test_the_view_turns_smoothly(opened):
    """The slider's frames as the browser shows them: 30 animation frames, each turning the
    worm and drawing the scene, on the software renderer of a headless machine (a GPU is
    faster); the time per frame is printed."""
    page, _ = opened
    ms = page.evaluate(
        """() => new Promise((done) => {
        let k = 0, t0 = 0;
        const frame = (now) => {
            if (k === 0) t0 = now;
            if (k === 30) { rollerworm.setWormAngle(0); done((now - t0) / 30); return; }
            rollerworm.setWormAngle(3 * ++k);
            requestAnimationFrame(frame);
        };
        requestAnimationFrame(frame);
    })"""
    )
    loaded = page.evaluate("performance.getEntriesByType('navigation')[0].duration")
    print(f"page loaded in {loaded:.0f} ms; {ms:.1f} ms per frame of the slider (SwiftShader)")
    assert ms < 250  # 4 frames a second at the least, even in software


def test_the_report_is_small_enough_to_open_and_names_its_files(report):
    size_mb = report.size_bytes / 1e6
    glb = (report.path.parent / "assembly.glb").stat().st_size / 1e6
    print(f"report.html: {size_mb:.2f} MB (the model {glb:.2f} MB), timings {report.timings}")
    assert size_mb < 8.0
    names = {p.relative_to(report.path.parent).as_posix() for p in report.files}
    for expected in ("tca/tca.json", "load/load.json", "stiffness/stiffness.json",
                     "analyze/contact_lines.png", "assembly.glb", "report.html"):  # fmt: skip
        assert expected in names
    assert report.check.passed
