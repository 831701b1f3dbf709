"""JSON Schemas of the design file and the search-space file, from the one table of keys.

Every field of :class:`~rollerworm.geometry.params.DriveParams` carries its type, unit, range,
default and meaning (:func:`~rollerworm.geometry.params._p`); :func:`design_schema` turns that
table into a JSON Schema (draft 2020-12) that editors with a TOML language server (taplo's
``#:schema`` directive, Even Better TOML) use to complete and validate a design file, and that
``check-jsonschema`` validates the samples with in CI. :func:`space_schema` does the same for
``rollerworm explore``'s SPACE.toml (:mod:`rollerworm.exploration.space`). The committed files
``schemas/*.schema.json`` are written by ``scripts/write_schemas.py`` and checked for drift by
``tests/test_schemas.py``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any

from .params import REQUIRED_KEYS, DriveParams

DRAFT = "https://json-schema.org/draft/2020-12/schema"


def _bounds(meta: Mapping[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    if meta["lo"] is not None:
        out["exclusiveMinimum" if meta["lo_open"] else "minimum"] = meta["lo"]
    if meta["hi"] is not None:
        out["maximum"] = meta["hi"]
    return out


def _value_schema(meta: Mapping[str, Any]) -> dict[str, Any]:
    """The schema of one value of a key (no description)."""
    if meta["kind"] is str:
        return (
            {"type": "string", "enum": list(meta["choices"])}
            if meta["choices"]
            else {"type": "string"}
        )
    kind = "integer" if meta["kind"] is int else "number"
    return {"type": kind, **_bounds(meta)}


def _describe(f: dataclasses.Field) -> str:
    meta = f.metadata
    unit = f" [{meta['unit']}]" if meta["unit"] else ""
    rule = (
        ""
        if f.default is not None or f.name in REQUIRED_KEYS
        else " (left out: set by its design rule)"
    )
    return f"{meta['doc']}{unit}{rule}"


def design_schema() -> dict[str, Any]:
    """The JSON Schema of a design file: one property per key, no other key allowed."""
    props: dict[str, Any] = {}
    for f in dataclasses.fields(DriveParams):
        meta = f.metadata
        prop: dict[str, Any] = {"description": _describe(f), **_value_schema(meta)}
        if meta["unit"]:
            prop["x-unit"] = meta["unit"]
        if f.default is not None:
            prop["default"] = str(f.default) if meta["kind"] is str else f.default
        props[f.name] = prop
    return {
        "$schema": DRAFT,
        "title": "rollerworm design file",
        "description": "An end-face roller enveloping worm drive (rollerworm CONFIG.toml). "
        "Lengths in mm; keys left out are set by the design rules.",
        "type": "object",
        "properties": props,
        "required": list(REQUIRED_KEYS),
        "additionalProperties": False,
    }


def space_schema() -> dict[str, Any]:
    """The JSON Schema of a search-space file: per searched key a range ``[lo, hi]``, a stepped
    range ``{range = [lo, hi], step = s}`` or ``{choices = [...]}``, each value the key's own."""
    props: dict[str, Any] = {}
    for f in dataclasses.fields(DriveParams):
        meta = f.metadata
        value = _value_schema(meta)
        choices = {
            "type": "object",
            "properties": {"choices": {"type": "array", "items": value, "minItems": 1}},
            "required": ["choices"],
            "additionalProperties": False,
        }
        forms: list[dict[str, Any]] = [choices]
        if meta["kind"] is not str:
            pair = {"type": "array", "items": value, "minItems": 2, "maxItems": 2}
            stepped = {
                "type": "object",
                "properties": {"range": pair, "step": {"type": "number", "exclusiveMinimum": 0}},
                "required": ["range"],
                "additionalProperties": False,
            }
            forms = [pair, stepped, choices]
        props[f.name] = {"description": _describe(f), "oneOf": forms}
    return {
        "$schema": DRAFT,
        "title": "rollerworm search space (rollerworm explore --space)",
        "description": "One entry per searched design key: [lo, hi], {range = [lo, hi], step = "
        "s} or {choices = [...]}; keys not listed come from the design file.",
        "type": "object",
        "properties": props,
        "additionalProperties": False,
        "minProperties": 1,
    }
