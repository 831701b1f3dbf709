"""The page of ``report.html``: sections of tables and pictures, and the 3D view, in one file.

The page is self-contained, so that it opens from the file system with no network: the
pictures are PNG data URIs, the assembly is a base64 GLB inside a ``<script>`` element, and
the viewer (three.js with rollerworm's view code, bundled by esbuild from ``report/web``) is
inlined from :mod:`rollerworm.report.assets`, with three.js's licence beside it. No element
refers to anything outside the page.
"""

from __future__ import annotations

import base64
import html
import json
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from enum import StrEnum
from importlib import resources
from typing import Any


class Verdict(StrEnum):
    """The badge of a section that passes or fails a criterion."""

    PASS = "pass"
    FAIL = "fail"
    NOTE = "note"  # a figure to look at, not a criterion


@dataclass(frozen=True)
class Table:
    """A table of text cells.

    Attributes:
        caption: What the table holds.
        header: The column heads.
        rows: The rows, each as long as ``header``; cells are plain text (escaped on output).
    """

    caption: str
    header: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]

    def __post_init__(self) -> None:
        for row in self.rows:
            if len(row) != len(self.header):
                raise ValueError(f"table {self.caption!r}: a row of {len(row)} cells")


@dataclass(frozen=True)
class Picture:
    """A PNG picture of the page.

    Attributes:
        png: The PNG file's bytes.
        alt: What it shows, for a reader who cannot see it.
    """

    png: bytes
    alt: str


@dataclass(frozen=True)
class Section:
    """One section of the report.

    Attributes:
        key: The section's id on the page (``#key``; the browser test screenshots each one).
        title: Its heading.
        meaning: One sentence on what the numbers mean.
        verdict: The badge and its text, or ``None``.
        tables: Its tables.
        pictures: Its pictures.
        notes: Lines listed under the tables (warnings, limits), plain text.
    """

    key: str
    title: str
    meaning: str
    verdict: tuple[Verdict, str] | None = None
    tables: tuple[Table, ...] = ()
    pictures: tuple[Picture, ...] = ()
    notes: tuple[str, ...] = ()


@dataclass(frozen=True)
class View:
    """The interactive 3D view.

    Attributes:
        glb: The assembly as a binary glTF file (:func:`rollerworm.export.glb.glb_bytes`).
        settings: The view's figures (``root``, ``worm_rate``, ``wheel_rate``, ``section``,
            ``kinds``), read by ``report/web/src/viewer.js``.
        caption: One sentence on the view.
    """

    glb: bytes
    settings: dict[str, Any] = field(default_factory=dict)
    caption: str = ""


def _cell(text: str) -> str:
    number = text.replace(".", "", 1).replace("-", "", 1).replace("e", "", 1).isdigit()
    return (
        f"<td class='num'>{html.escape(text)}</td>" if number else f"<td>{html.escape(text)}</td>"
    )


def _table(table: Table) -> str:
    head = "".join(f"<th>{html.escape(h)}</th>" for h in table.header)
    body = "".join("<tr>" + "".join(_cell(c) for c in row) + "</tr>" for row in table.rows)
    return f"<table><caption>{html.escape(table.caption)}</caption><tr>{head}</tr>{body}</table>"


def _picture(picture: Picture) -> str:
    data = base64.b64encode(picture.png).decode("ascii")
    return f"<img alt='{html.escape(picture.alt)}' src='data:image/png;base64,{data}'>"


def _section(section: Section) -> str:
    badge = ""
    if section.verdict is not None:
        kind, text = section.verdict
        badge = f"<span class='badge {kind.value}'>{html.escape(text)}</span>"
    notes = ""
    if section.notes:
        notes = "<ul class='notes'>" + "".join(f"<li>{html.escape(n)}</li>" for n in section.notes)
        notes += "</ul>"
    return (
        f"<section id='{section.key}'><h2>{html.escape(section.title)}{badge}</h2>"
        f"<p class='meaning'>{html.escape(section.meaning)}</p>"
        + "".join(_table(t) for t in section.tables)
        + notes
        + "".join(_picture(p) for p in section.pictures)
        + "</section>"
    )


def _view(view: View) -> str:
    kinds = view.settings.get("kinds", {})
    boxes = "".join(
        f"<label><input type='checkbox' data-kind='{html.escape(k)}' checked> "
        f"{html.escape(label)}</label>"
        for k, label in kinds.items()
    )
    section = view.settings["section"]
    lo, hi, at = section["min"], section["max"], section["default"]
    step = 10 ** math.floor(math.log10((hi - lo) / 400))  # a round step: 0.01 mm for the sample
    return (
        "<section id='view'><h2>3D view</h2>"
        f"<p class='meaning'>{html.escape(view.caption)}</p>"
        "<div id='rw-canvas'></div>"
        f"<div class='controls'>{boxes}</div>"
        "<div class='controls'><label>worm angle "
        "<input type='range' id='rw-angle' min='0' max='360' step='0.5' value='0'></label>"
        "<span id='rw-angle-value'></span><button id='rw-play' type='button'>Turn</button>"
        "<button id='rw-home' type='button'>Reset view</button></div>"
        "<div class='controls'><label><input type='checkbox' id='rw-section'> section</label>"
        f"<label>plane at <input type='range' id='rw-section-offset' min='{lo:.3f}' "
        f"max='{hi:.3f}' step='{step:g}' value='{at:.3f}'></label>"
        "<span id='rw-section-value'></span></div></section>"
    )


def _script_text(text: str) -> str:
    """``text`` safe inside a ``<script>`` element (no ``</script`` or ``<!--`` in it)."""
    return text.replace("</", "<\\/").replace("<!--", "<\\!--")


def _asset(name: str) -> str:
    """The text of ``report/assets/NAME`` (package data)."""
    return (resources.files("rollerworm.report") / "assets" / name).read_text(encoding="utf-8")


def viewer_script() -> str:
    """The bundled viewer (three.js and the view code), preceded by three.js's licence."""
    licence = _asset("three-LICENSE.txt").replace("*/", "* /")
    code = _asset("viewer.js")
    return f"/* three.js (npm package 'three', bundled by esbuild), licence:\n{licence}*/\n{code}"


def report_html(
    title: str, subtitle: str, sections: Sequence[Section], view: View | None = None
) -> str:
    """The whole page.

    Args:
        title: The page's heading and title.
        subtitle: The line under it (what made the report).
        sections: The sections, in order after the 3D view.
        view: The 3D view, or ``None`` for a page without it.

    Returns:
        The HTML text (UTF-8 when written).
    """
    keys = ([("view", "3D view")] if view is not None else []) + [
        (s.key, s.title) for s in sections
    ]
    nav = "".join(f"<a href='#{k}'>{html.escape(t)}</a>" for k, t in keys)
    parts = [
        "<!doctype html><html lang='en'><head><meta charset='utf-8'>",
        "<meta name='viewport' content='width=device-width,initial-scale=1'>",
        f"<title>{html.escape(title)}</title><style>{_asset('report.css')}</style></head><body>",
        f"<header><h1>{html.escape(title)}</h1><p>{html.escape(subtitle)}</p></header>",
        f"<nav>{nav}</nav>",
    ]
    if view is not None:
        parts.append(_view(view))
    parts += [_section(s) for s in sections]
    if view is not None:
        model = base64.b64encode(view.glb).decode("ascii")
        parts += [
            f"<script id='rw-model' type='application/octet-stream'>{model}</script>",
            "<script id='rw-view' type='application/json'>"
            f"{_script_text(json.dumps(view.settings))}</script>",
            f"<script>{_script_text(viewer_script())}</script>",
        ]
    parts.append("</body></html>\n")
    return "".join(parts)
