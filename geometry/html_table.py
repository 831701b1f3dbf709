"""A small HTML table, for the notebook display of designs and results (``_repr_html_``)."""

from __future__ import annotations

import html
from collections.abc import Iterable


def html_table(caption: str, rows: Iterable[tuple[str, object]]) -> str:
    """``<table>`` of ``(name, value)`` rows under a caption, every text escaped; floats with 6
    significant digits."""

    def cell(value: object) -> str:
        text = f"{value:.6g}" if isinstance(value, float) else str(value)
        return html.escape(text)

    body = "".join(
        f"<tr><th style='text-align:left'>{html.escape(name)}</th><td>{cell(value)}</td></tr>"
        for name, value in rows
    )
    return f"<table><caption>{html.escape(caption)}</caption>{body}</table>"
