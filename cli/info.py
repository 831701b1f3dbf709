"""``rollerworm info``: every resolved dimension, rollers in mesh, undercut margin, warnings.

The text form is a table for people: one line per key, labels aligned, the unit after the
value (taken from the key's suffix), ranges as ``lo .. hi``; ``--json`` prints the keys of
:func:`rollerworm.geometry.summary.describe` as they are.
"""

from __future__ import annotations

import argparse
import json

# key suffix -> unit shown after the value
_UNITS = (("_mm3", "mm^3"), ("_mm", "mm"), ("_deg", "deg"))


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``rollerworm info``."""
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")


def _split_unit(key: str) -> tuple[str, str]:
    for suffix, unit in _UNITS:
        if key.endswith(suffix):
            return key[: -len(suffix)], unit
    return key, ""


def _number(x) -> str:
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, float):
        return (
            f"{x:.4g}"
            if abs(x) >= 1e4 or (x and abs(x) < 1e-3)
            else f"{x:.4f}".rstrip("0").rstrip(".")
        )
    return str(x)


def _value(value, unit: str) -> str:
    """One value as people read it, with its unit."""
    tail = f" {unit}" if unit else ""
    if value is None:
        return "-"
    if isinstance(value, dict) and set(value) == {"min", "max"}:
        return f"{value['min']} to {value['max']}{tail}"
    if isinstance(value, dict):  # nested keys carry their own unit suffix
        items = []
        for k, v in value.items():
            label, inner = _split_unit(k)
            shown = _value(v, inner or unit)
            items.append(shown if k == "kind" else f"{label.replace('_', ' ')} {shown}")
        return ", ".join(items)
    if isinstance(value, (list, tuple)) and len(value) == 2:
        return f"{_number(value[0])} .. {_number(value[1])}{tail}"
    return f"{_number(value)}{tail}"


def format_summary(summary: dict) -> list[str]:
    """The lines ``rollerworm info`` prints for a :func:`describe` summary."""
    rows = [
        (_split_unit(k)[0].replace("_", " "), _value(v, _split_unit(k)[1]))
        for k, v in summary.items()
        if k != "warnings"
    ]
    width = max(len(label) for label, _ in rows)
    lines = [f"{label:<{width}}  {value}" for label, value in rows]
    warnings = summary.get("warnings") or []
    lines.append(f"{'warnings':<{width}}  {'none' if not warnings else warnings[0]}")
    lines += [f"{'':<{width}}  {w}" for w in warnings[1:]]
    return lines


def run(args: argparse.Namespace, params) -> int:
    """``rollerworm info``: print every resolved dimension of the design."""
    from ..pipelines.info import run_info

    summary = run_info(params)
    print(json.dumps(summary, indent=2) if args.json else "\n".join(format_summary(summary)))
    return 0
