"""JSON Schema of the tolerance file (``rollerworm tolerance --tolerances``), from the assembly
errors' own table (:data:`~rollerworm.contact.errors.ERROR_RANGES`) and the tolerance keys
(:mod:`.spec`); written to ``schemas/tolerances.schema.json`` like the design file's
(:mod:`rollerworm.geometry.schema`)."""

from __future__ import annotations

from typing import Any

from ..contact.errors import ERROR_RANGES, PER_ROLLER, AssemblyErrors
from ..geometry.schema import DRAFT
from .spec import DEFAULT_SIGMAS, SIGMA_RANGE, Distribution


def tolerance_schema() -> dict[str, Any]:
    """One table per assembly error: its band, centre, distribution, sigmas (and per_roller)."""
    props: dict[str, Any] = {}
    for name, limit in ERROR_RANGES.items():
        unit = limit.unit
        fields: dict[str, Any] = {
            "tolerance": {
                "description": f"half-width of the band (+-) [{unit}]",
                "type": "number",
                "exclusiveMinimum": 0,
                "maximum": limit.hi,
            },
            "nominal": {
                "description": f"centre of the band [{unit}] (default 0)",
                "type": "number",
                "minimum": limit.lo,
                "maximum": limit.hi,
                "default": 0,
            },
            "distribution": {
                "description": "normal (the band at `sigmas` standard deviations) or uniform",
                "type": "string",
                "enum": [d.value for d in Distribution],
                "default": Distribution.NORMAL.value,
            },
            "sigmas": {
                "description": "a normal error's band in standard deviations",
                "type": "number",
                "minimum": SIGMA_RANGE.lo,
                "maximum": SIGMA_RANGE.hi,
                "default": DEFAULT_SIGMAS,
            },
        }
        if name in PER_ROLLER:
            fields["per_roller"] = {
                "description": "draw one value for every roller",
                "type": "boolean",
                "default": False,
            }
        props[name] = {
            "description": f"{AssemblyErrors.doc(name)} [{unit}]",
            "type": "object",
            "properties": fields,
            "required": ["tolerance"],
            "additionalProperties": False,
        }
    return {
        "$schema": DRAFT,
        "title": "rollerworm tolerance file (rollerworm tolerance --tolerances)",
        "description": "One table per assembly error, e.g. centre_distance = {tolerance = "
        "0.010}; errors not listed stay 0.",
        "type": "object",
        "properties": props,
        "additionalProperties": False,
        "minProperties": 1,
    }
