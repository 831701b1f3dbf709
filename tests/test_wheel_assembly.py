"""The wheel solids and the placed assembly: names, counts, analytic volumes, placement."""

from __future__ import annotations

import math

import numpy as np
import pytest
from cad_samples import built, sample  # noqa: F401  (fixture)

from rollerworm.cad import surfaces as sf


def _names(assy):
    out = []
    for child in assy.children:
        out.append(child.name)
        out += _names(child)
    return out


def test_roller_and_pin_volumes_are_analytic(sample):
    _, d, model = sample
    parts = model.wheel_parts
    r_pin = d.pin_diameter / 2
    assert sf.volume(parts.rollers[-1]) == pytest.approx(
        math.pi * (d.R**2 - r_pin**2) * (d.u_max - d.u_min), rel=1e-9
    )
    assert sf.volume(parts.pins[0]) == pytest.approx(
        math.pi * r_pin**2 * (d.u_max + d.wheel_thickness - d.u_min), rel=1e-9
    )


def test_wheel_step_has_named_disk_rollers_and_pins(sample, tmp_path):
    import cadquery as cq

    from rollerworm.export.step import write_assembly

    _, d, model = sample
    write_assembly(tmp_path / "wheel.step", model.wheel)
    names = _names(cq.Assembly.importStep(str(tmp_path / "wheel.step")))
    width = max(2, len(str(d.z2)))
    expected = (
        ["disk"]
        + [f"roller_{j:0{width}d}" for j in range(1, d.z2 + 1)]
        + [f"pin_{j:0{width}d}" for j in range(1, d.z2 + 1)]
    )
    assert sorted(names) == sorted(expected)
    assert (
        len(cq.importers.importStep(str(tmp_path / "wheel.step")).solids().vals()) == 2 * d.z2 + 1
    )


@pytest.mark.proof  # names in assembly.step are in the default set: tests/test_files.py
@pytest.mark.parametrize("name", ["paper-a75-z20", "split"])  # the wheel code is shared
def test_assembly_step_holds_worm_and_wheel(name, tmp_path):
    import cadquery as cq

    from rollerworm.export.step import write_assembly

    d, model = built(name)
    write_assembly(tmp_path / "assembly.step", model.assembly)
    back = cq.Assembly.importStep(str(tmp_path / "assembly.step"))
    names = _names(back)
    assert "worm" in names and "wheel" in names and "roller_01" in names
    solids = back.toCompound().Solids()
    assert len(solids) == 2 * d.z2 + 2
    vols = sorted(sf.volume(s.wrapped) for s in solids)
    assert any(v == pytest.approx(sf.volume(model.worm_solid.shape), rel=1e-6) for v in vols)


@pytest.mark.parametrize("name", ["paper-a75-z20", "left-hand"])
@pytest.mark.parametrize("phi1_deg", [0.0, 37.0])
def test_assembly_places_rollers_where_the_envelope_puts_them(name, phi1_deg):
    """Roller j's centre in the assembly equals eq. (22)'s roller pose, mapped S1 -> Sn.

    eq. (22) models a left hand as the mirror z1 -> -z1 of the right hand, which maps the
    wheel's roller j onto roller -j: the physical roller is the one numbered -j mod Z2.
    """
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps

    from rollerworm.cad.assembly import wheel_placement
    from rollerworm.cad.model import build

    d, _ = built(name)
    model = build(d, phi1_deg)
    env, phi1 = d.envelope, math.radians(phi1_deg)
    t = wheel_placement(d, phi1)
    for j in (0, 3):
        props = GProp_GProps()
        BRepGProp.VolumeProperties_s(model.wheel_parts.rollers[(d.hand * j) % d.z2], props)
        c = props.CentreOfMass().Transformed(t).Coord()
        # independent: roller centre in S0 -> S1 by eq. (22), then S1 -> Sn (rotate by -phi1)
        phi2 = env.wheel_angle(phi1, j, d.z2)
        r1 = env.to_worm(np.array([0.0, 0.0, (d.u_min + d.u_max) / 2]), phi1, phi2)
        rn = np.array(
            [
                r1[0] * math.cos(phi1) + r1[1] * math.sin(phi1),
                -r1[0] * math.sin(phi1) + r1[1] * math.cos(phi1),
                r1[2],
            ]
        )
        assert np.allclose(c, rn, atol=1e-9)


def test_build123d_conversion_keeps_parts_and_volumes():
    d, model = built("paper-a75-z20")
    parts = model.to_build123d()
    # same geometry: equal by our integration; build123d's own (OCCT default order) is close
    assert sf.volume(parts["worm"].wrapped) == pytest.approx(
        sf.volume(model.worm_solid.shape), rel=1e-12
    )
    assert parts["worm"].volume == pytest.approx(sf.volume(model.worm_solid.shape), rel=1e-5)
    labels = sorted(c.label for c in parts["wheel"].children)
    assert labels[0] == "disk" and len(labels) == 2 * d.z2 + 1
