"""Drive parameters: one frozen dataclass, read from TOML with ``key=value`` overrides.

Every field carries its unit, its allowed range and a one-line meaning in its metadata;
:func:`load_params` and :func:`params_from_mapping` check type and range field by field and
raise :class:`~rollerworm.geometry.errors.DesignError` naming the key. Fields whose default is
``None`` are derived by a documented design rule in :mod:`rollerworm.geometry.design`.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
from collections.abc import Iterable, Mapping, Sequence
from collections.abc import Set as AbstractSet
from dataclasses import dataclass, field
from enum import StrEnum
from pathlib import Path
from typing import Any

from .catalogue import NO_ROLLER, designations
from .choices import BoreFeatureKind, Hand, Layout
from .errors import DesignError
from .toml_file import read_toml


def _p(
    default: Any,
    kind: type,
    lo: float | None = None,
    hi: float | None = None,
    *,
    lo_open: bool = False,
    unit: str = "",
    doc: str = "",
    choices: Iterable[str] | None = None,
) -> Any:
    """Field with validation metadata (kind: float, int or str).

    ``choices`` (str fields) are the allowed values; members of a :class:`~enum.StrEnum` there
    (or the enum class itself) make the validated value that enum's member.
    """
    allowed = None if choices is None else tuple(choices)
    enum = type(allowed[0]) if allowed and isinstance(allowed[0], StrEnum) else None
    allowed = None if allowed is None else tuple(str(c) for c in allowed)
    return field(
        default=default,
        metadata=dict(
            kind=kind, lo=lo, hi=hi, lo_open=lo_open, unit=unit, doc=doc, choices=allowed, enum=enum
        ),
    )


@dataclass(frozen=True)
class DriveParams:
    """User parameters of an end-face roller enveloping worm drive (lengths in mm).

    Fields left at ``None`` are derived by the design rules of
    :func:`rollerworm.geometry.design.resolve`.
    """

    # the key table keeps one key to a line or two, so that it reads as a table
    # fmt: off
    centre_distance: float = _p(None, float, 5.0, 5000.0, unit="mm",
                                doc="centre distance a between worm and wheel axes")
    worm_starts: int = _p(1, int, 1, 12, doc="number of worm threads Z1")
    roller_count: int = _p(None, int, 3, 500, doc="number of rollers on the wheel Z2")
    roller_radius: float = _p(None, float, 0.0, 1000.0, lo_open=True, unit="mm",
                              doc="roller radius R")
    throat_coefficient: float = _p(0.16, float, 0.0, 1.0, lo_open=True,
                                   doc="k1: worm reference radius r1 = k1 * a")
    worm_reference_radius: float | None = _p(None, float, 0.0, 2500.0, lo_open=True, unit="mm",
                                             doc="r1, overrides k1 * a")
    worm_tip_radius: float | None = _p(None, float, 0.0, 2500.0, lo_open=True, unit="mm",
                                       doc="worm tip (outside) radius, rule r1 + R/2")
    worm_root_radius: float | None = _p(None, float, 0.0, 2500.0, lo_open=True, unit="mm",
                                        doc="worm root radius, rule r1 - R/2")
    root_clearance: float | None = _p(None, float, 0.0, 100.0, lo_open=True, unit="mm",
                                      doc="roller free end to worm root, rule 0.15 R")
    tip_clearance: float | None = _p(None, float, 0.0, 100.0, lo_open=True, unit="mm",
                                     doc="wheel face to worm tip, rule 0.15 R")
    roller_u_min: float | None = _p(None, float, 0.0, 2500.0, lo_open=True, unit="mm",
                                    doc="roller free end along u, rule root radius + "
                                        "root_clearance")
    roller_u_max: float | None = _p(None, float, 0.0, 2500.0, lo_open=True, unit="mm",
                                    doc="wheel face along u, rule tip radius + tip_clearance")
    worm_length: float | None = _p(None, float, 0.0, 10000.0, lo_open=True, unit="mm",
                                   doc="worm length, centred on z1 = 0; rule: longest valid worm")
    hand: Hand = _p(Hand.RIGHT, str, choices=Hand, doc="thread hand")
    layout: Layout = _p(Layout.SINGLE, str, choices=Layout,
                     doc="single: both flanks enveloped; split: two sections, one flank each")
    split_gap: float | None = _p(None, float, 0.0, 1000.0, lo_open=True, unit="mm",
                                 doc="axial gap between the two sections of a split worm, rule R")
    flank_relief: float = _p(0.1, float, 0.0, 10.0, lo_open=True, unit="mm",
                             doc="relief of the passive flank of a split worm section")
    split_adjustment: float = _p(0.1, float, 0.0, 1.0, lo_open=True, unit="mm",
                                 doc="split worm: how far section B can be moved along the "
                                     "axis either way to take the play out (shims, nut)")
    print_clearance: float = _p(0.0, float, 0.0, 2.0, unit="mm",
                                doc="3D printing: every worm flank moved this far into the worm "
                                    "(0.1-0.3 mm for printed parts; 0 for machining)")
    min_thread_land: float | None = _p(None, float, 0.0, 1000.0, unit="mm",
                                       doc="smallest axial thread land at the tip, rule 0.1 R")
    min_roller_gap: float | None = _p(None, float, 0.0, 1000.0, unit="mm",
                                      doc="smallest gap between neighbouring rollers, rule 0.2 R")
    worm_bore_diameter: float = _p(0.0, float, 0.0, 5000.0, unit="mm",
                                   doc="worm bore diameter, 0 for a solid worm")
    worm_chamfer: float = _p(0.5, float, 0.0, 100.0, unit="mm", doc="chamfer of the worm ends")
    wheel_thickness: float | None = _p(None, float, 0.0, 1000.0, lo_open=True, unit="mm",
                                       doc="wheel disk thickness, rule 1.5 R")
    wheel_bore_diameter: float | None = _p(None, float, 0.0, 10000.0, unit="mm",
                                           doc="wheel bore diameter, rule 0.3 a")
    pin_diameter: float | None = _p(None, float, 0.0, 1000.0, lo_open=True, unit="mm",
                                    doc="roller pin diameter, rule R")
    # bore features for mounting (rules and sources: rollerworm.geometry.mounting)
    worm_bore_feature: BoreFeatureKind = _p(BoreFeatureKind.NONE, str,
                                            choices=BoreFeatureKind,
                                            doc="worm bore feature: DIN 6885-1 keyway, double-D "
                                                "flat or radial set screw hole; needs "
                                                "worm_bore_diameter")
    worm_keyway_width: float | None = _p(None, float, 0.0, 1000.0, lo_open=True, unit="mm",
                                         doc="worm keyway width b, rule DIN 6885-1 from the bore")
    worm_keyway_depth: float | None = _p(None, float, 0.0, 1000.0, lo_open=True, unit="mm",
                                         doc="worm keyway depth beyond the bore, rule DIN "
                                             "6885-1 hub depth t2")
    worm_flat_depth: float | None = _p(None, float, 0.0, 1000.0, lo_open=True, unit="mm",
                                       doc="depth of each flat of a double-D worm bore, "
                                           "rule 0.1 x bore")
    worm_setscrew_size: float | None = _p(None, float, 0.0, 100.0, lo_open=True, unit="mm",
                                          doc="set screw thread M D (ISO 261 coarse), rule "
                                              "largest D <= bore/2")
    wheel_bore_feature: BoreFeatureKind = _p(BoreFeatureKind.NONE, str,
                                             choices=(BoreFeatureKind.NONE,
                                                      BoreFeatureKind.KEYWAY),
                                             doc="wheel bore feature: DIN 6885-1 keyway through "
                                                 "disk and hub")
    wheel_keyway_width: float | None = _p(None, float, 0.0, 1000.0, lo_open=True, unit="mm",
                                          doc="wheel keyway width b, rule DIN 6885-1 from the bore")
    wheel_keyway_depth: float | None = _p(None, float, 0.0, 1000.0, lo_open=True, unit="mm",
                                          doc="wheel keyway depth beyond the bore, rule DIN "
                                              "6885-1 hub depth t2")
    # load capacity (rollerworm.load; defaults and sources: docs/model.md section 11)
    roller: str = _p(NO_ROLLER, str, choices=designations(),
                     doc="catalogue roller (rollerworm.geometry.catalogue): sets R = D/2, the pin "
                         "diameter and the roller working length; 'none' for a plain roller")
    worm_youngs_modulus: float = _p(206000.0, float, 1000.0, 1.0e6, unit="MPa",
                                    doc="Young's modulus of the worm (steel 206000 MPa)")
    worm_poisson_ratio: float = _p(0.3, float, 0.0, 0.5, doc="Poisson's ratio of the worm")
    roller_youngs_modulus: float = _p(206000.0, float, 1000.0, 1.0e6, unit="MPa",
                                      doc="Young's modulus of the rollers (steel 206000 MPa)")
    roller_poisson_ratio: float = _p(0.3, float, 0.0, 0.5, doc="Poisson's ratio of the rollers")
    allowable_contact_pressure: float = _p(1500.0, float, 1.0, 10000.0, unit="MPa",
                                           doc="allowable Hertz pressure (1500 MPa: case-hardened "
                                               "steel, ISO 6336-5 quality MQ)")
    lubricant_viscosity: float = _p(0.194, float, 1e-4, 100.0, unit="Pa s",
                                    doc="dynamic viscosity at the working temperature (ISO VG 220 "
                                        "mineral oil at 40 C: 220 mm2/s x 880 kg/m3)")
    lubricant_pressure_viscosity: float = _p(20.0, float, 0.0, 100.0, unit="1/GPa",
                                             doc="pressure-viscosity coefficient alpha of the "
                                                 "lubricant (mineral oil about 20 1/GPa)")
    worm_roughness: float = _p(0.4, float, 0.0, 50.0, unit="um",
                               doc="rms roughness Rq of the worm flank (ground: 0.4 um)")
    roller_roughness: float = _p(0.2, float, 0.0, 50.0, unit="um",
                                 doc="rms roughness Rq of the roller (bearing outer ring: 0.2 um)")
    friction_coefficient: float = _p(0.05, float, 0.0, 1.0,
                                     doc="Coulomb friction coefficient of the lubricated contact")
    # stiffness (rollerworm.load.stiffness; docs/model.md section 17)
    worm_bearing_span: float | None = _p(None, float, 0.0, 10000.0, lo_open=True, unit="mm",
                                         doc="distance between the centres of the worm shaft's "
                                             "bearings, rule worm_length + root diameter")
    # fmt: on

    @classmethod
    def keys(cls) -> tuple[str, ...]:
        """All configuration keys, in declaration order."""
        return tuple(f.name for f in dataclasses.fields(cls))

    def replace(self, **changes: Any) -> DriveParams:
        """Return a copy with ``changes`` applied and validated."""
        merged = {k: getattr(self, k) for k in self.keys()}
        merged.update(changes)
        return params_from_mapping(merged, explicit=self.explicit_keys | set(changes))

    @property
    def explicit_keys(self) -> frozenset[str]:
        """Keys the user set (not left to a default)."""
        return getattr(self, "_explicit", frozenset())


_FIELDS = {f.name: f for f in dataclasses.fields(DriveParams)}
REQUIRED_KEYS = ("centre_distance", "roller_count", "roller_radius")
"""The keys a design must set (no design rule derives them)."""


def _check_value(name: str, value: Any) -> Any:
    meta = _FIELDS[name].metadata
    kind = meta["kind"]
    if value is None:
        if _FIELDS[name].default is None and name not in REQUIRED_KEYS:
            return None
        raise DesignError(f"{name} must be set", name)
    if kind is str:
        if isinstance(value, int) and not isinstance(value, bool) and str(value) in meta["choices"]:
            value = str(value)  # a numeric designation read as TOML (roller=6200)
        if not isinstance(value, str) or value not in meta["choices"]:
            raise DesignError(f"{name} {value!r} is not one of {', '.join(meta['choices'])}", name)
        return value if meta["enum"] is None else meta["enum"](value)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise DesignError(f"{name} must be a number, got {type(value).__name__} {value!r}", name)
    lo, hi, unit = meta["lo"], meta["hi"], meta["unit"]
    left = "(" if meta["lo_open"] else "["
    if kind is int:
        if isinstance(value, float):
            raise DesignError(f"{name} must be an integer, got {value!r}", name)
        if abs(value) > 10**15:  # too long to print, and beyond every range
            raise DesignError(
                f"{name} ({len(str(abs(value)))}-digit integer) is out of range "
                f"{left}{lo:g}, {hi:g}]",
                name,
            )
    else:
        try:
            value = float(value)
        except OverflowError:  # an integer beyond the float range
            raise DesignError(
                f"{name} ({len(str(abs(value)))}-digit number) is out of range "
                f"{left}{lo:g}, {hi:g}]",
                name,
            ) from None
        if not math.isfinite(value):
            raise DesignError(f"{name} must be finite, got {value!r}", name)
    lo_bad = value <= lo if meta["lo_open"] else value < lo
    if lo_bad or value > hi:
        raise DesignError(
            f"{name} {value:g}{' ' + unit if unit else ''} is out of range {left}{lo:g}, {hi:g}]",
            name,
        )
    return value


def params_from_mapping(
    values: Mapping[str, Any], explicit: AbstractSet[str] | None = None
) -> DriveParams:
    """Validate a flat mapping of configuration keys into :class:`DriveParams`.

    Args:
        values: Key to value; unknown keys are errors, missing keys take defaults.
        explicit: Keys to record as set by the user (default: the keys of ``values``).

    Returns:
        The validated parameters.

    Raises:
        DesignError: Unknown key, missing required key, wrong type, NaN/inf or out of range.
    """
    unknown = sorted(set(values) - set(_FIELDS))
    if unknown:
        raise DesignError(
            f"unknown parameter {unknown[0]!r}; known: {', '.join(_FIELDS)}", unknown[0]
        )
    for name in REQUIRED_KEYS:
        if values.get(name) is None:
            raise DesignError(f"{name} must be set ({_FIELDS[name].metadata['doc']})", name)
    checked = {
        name: _check_value(name, values.get(name, _FIELDS[name].default)) for name in _FIELDS
    }
    params = DriveParams(**checked)
    object.__setattr__(params, "_explicit", frozenset(values if explicit is None else explicit))
    return params


def parse_override(text: str) -> tuple[str, Any]:
    """Parse one ``key=value`` override; the value is read as TOML, else as a bare string.

    Raises:
        DesignError: The text has no ``=`` or an empty key.
    """
    key, sep, raw = text.partition("=")
    key, raw = key.strip(), raw.strip()
    if not sep or not key:
        raise DesignError(f"--set expects key=value, got {text!r}", None)
    try:
        value = tomllib.loads(f"v = {raw}")["v"]
    except tomllib.TOMLDecodeError:
        value = raw
    if isinstance(value, str) and value.lower() in ("nan", "inf", "+inf", "-inf"):
        value = float(value)
    return key, value


def load_params(path: str | Path | None, overrides: Sequence[str] = ()) -> DriveParams:
    """Read a TOML design file and apply ``key=value`` overrides.

    Args:
        path: TOML file with flat keys (see :class:`DriveParams`), or ``None`` to start empty.
        overrides: ``key=value`` strings, applied in order after the file.

    Returns:
        The validated parameters.

    Raises:
        DesignError: Missing or malformed file, or any invalid key or value.
    """
    values: dict[str, Any] = {}
    if path is not None:
        values = read_toml(path, "config file", None)
        nested = [k for k, v in values.items() if isinstance(v, dict)]
        if nested:
            raise DesignError(
                f"config tables are not supported ([{nested[0]}]); use flat keys", nested[0]
            )
    for text in overrides:
        key, value = parse_override(text)
        values[key] = value
    return params_from_mapping(values)


def key_unit(name: str) -> str:
    """Unit of design key ``name`` (``""`` for a dimensionless or unknown key)."""
    return _FIELDS[name].metadata["unit"] if name in _FIELDS else ""


def format_value(name: str, value: Any) -> str:
    """``value`` of parameter ``name`` with its unit, for error messages (``"7 mm"``)."""
    unit = key_unit(name)
    shown = f"{value:.4g}" if isinstance(value, float) else str(value)
    return f"{shown} {unit}" if unit else shown


def describe_parameters() -> list[dict[str, Any]]:
    """Table of every key with unit, range and meaning (for docs and ``--help``)."""
    rows = []
    for name, f in _FIELDS.items():
        m = f.metadata
        rows.append(
            dict(
                key=name,
                unit=m["unit"],
                default=f.default,
                doc=m["doc"],
                range=m["choices"] or (m["lo"], m["hi"]),
            )
        )
    return rows
