"""Worm and wheel placed together: a named assembly tree, and the same as a cadquery ``Assembly``.

Frame of the assembly: the worm fixed frame ``Sn`` (worm axis ``z``, wheel axis parallel to
``y`` through ``(a, 0, 0)``). The worm, turned by ``phi1``, sits at ``r_n = Rz(-phi1) r1``;
the wheel, turned by ``phi2 = hand i21 phi1``, at ``r_n = T r_m`` with ``r_m = Rz(phi2) r2``
and ``T: x_n = a - x_m, y_n = z_m, z_n = y_m`` (inverse of the ``Sn -> Sm`` relation of
:mod:`rollerworm.geometry.envelope`; a proper rotation plus translation).

The tree (:class:`Node`) is plain OCP: the STEP writer (:mod:`rollerworm.cad.step_io`) turns it
into an XCAF document without loading cadquery (whose import costs ~0.9 s and ~170 MiB);
:func:`to_cadquery` gives the same tree as a cadquery ``Assembly`` for the Python API.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from OCP.gp import gp_Ax1, gp_Dir, gp_Pnt, gp_Trsf
from OCP.Quantity import Quantity_Color, Quantity_ColorRGBA, Quantity_TypeOfColor

from ..geometry.design import Design
from .colours import part_rgb


@dataclass(frozen=True)
class Node:
    """One node of a named assembly: a part (``shape``) or a group (``children``).

    Attributes:
        name: Part or group name (``worm``, ``wheel``, ``disk``, ``roller_01`` ..); a part's
            colour follows its kind (:func:`part_rgb`).
        shape: The part's ``TopoDS_Shape``; ``None`` for a group.
        children: The group's nodes, in order.
        placement: Location in the parent's frame; ``None`` is the identity.
    """

    name: str
    shape: object = None
    children: tuple = ()
    placement: gp_Trsf | None = None


def wheel_angle(design: Design, phi1: float) -> float:
    """Wheel angle (rad) at worm angle ``phi1`` (rad); a left-hand wheel turns the other way."""
    return design.hand * design.i21 * phi1


def worm_placement(phi1: float) -> gp_Trsf:
    """Transformation S1 -> Sn of the worm turned by ``phi1`` (rad)."""
    t = gp_Trsf()
    t.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), -phi1)
    return t


def wheel_placement(design: Design, phi1: float) -> gp_Trsf:
    """Transformation S2 -> Sn of the wheel at the wheel angle matching worm angle ``phi1``."""
    turn = gp_Trsf()
    turn.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), wheel_angle(design, phi1))
    frame = gp_Trsf()
    frame.SetValues(-1, 0, 0, design.a, 0, 0, 1, 0, 0, 1, 0, 0)
    return frame.Multiplied(turn)


def part_colour(name: str) -> Quantity_ColorRGBA:
    """The colour of a named part as OCCT stores it (:func:`part_rgb` read as sRGB, opaque)."""
    return Quantity_ColorRGBA(
        Quantity_Color(*part_rgb(name), Quantity_TypeOfColor.Quantity_TOC_sRGB), 1.0
    )


def part_linear_rgb(name: str) -> tuple[float, float, float]:
    """The colour of a named part in linear RGB (0..1), as OCCT converts :func:`part_rgb`."""
    r, g, b = part_colour(name).GetRGB().Values(Quantity_TypeOfColor.Quantity_TOC_RGB)
    return (r, g, b)


def matrix(trsf: gp_Trsf) -> np.ndarray:
    """A ``gp_Trsf`` as a 4x4 homogeneous matrix (mm) acting on column vectors."""
    m = np.eye(4)
    for i in range(3):
        for j in range(4):
            m[i, j] = trsf.Value(i + 1, j + 1)
    return m


def wheel_tree(wheel_parts) -> Node:
    """The wheel's named solids (``disk``, ``roller_01`` .., ``pin_01`` ..) as a group in S2."""
    return Node("wheel", children=tuple(Node(name, solid) for name, solid in wheel_parts.named()))


def drive_tree(design: Design, worm_shape, wheel_parts, phi1: float) -> Node:
    """Worm and wheel placed in the worm fixed frame Sn at worm angle ``phi1`` (rad)."""
    return Node(
        "drive",
        children=(
            Node("worm", worm_shape, placement=worm_placement(phi1)),
            replace(wheel_tree(wheel_parts), placement=wheel_placement(design, phi1)),
        ),
    )


def tree_of(assembly) -> Node:
    """The :class:`Node` tree of a cadquery ``Assembly`` (read by its attributes only).

    Raises:
        ValueError: A node holds both a shape and children (not made by rollerworm).
    """
    if assembly.obj is not None and assembly.children:
        raise ValueError(f"assembly node {assembly.name!r} holds a shape and children")
    shape = None if assembly.obj is None else assembly.obj.wrapped
    return Node(
        assembly.name,
        shape,
        tuple(tree_of(c) for c in assembly.children),
        assembly.loc.wrapped.Transformation(),
    )


def to_cadquery(node: Node):
    """The tree as a cadquery ``Assembly``, each part coloured by its kind (imports cadquery)."""
    import cadquery as cq

    assy = cq.Assembly(name=node.name)
    for child in node.children:
        loc = cq.Location(child.placement) if child.placement is not None else None
        if child.shape is not None:
            assy.add(
                cq.Solid(child.shape),
                name=child.name,
                color=cq.Color(*part_rgb(child.name)),
                loc=loc,
            )
        else:
            assy.add(to_cadquery(child), name=child.name, loc=loc)
    return assy


def wheel_assembly(wheel_parts):
    """The wheel's named solids as a cadquery assembly in its own frame S2."""
    return to_cadquery(wheel_tree(wheel_parts))


def drive_assembly(design: Design, worm_shape, wheel_parts, phi1: float):
    """Worm and wheel as a cadquery assembly in the worm fixed frame Sn at ``phi1`` (rad)."""
    return to_cadquery(drive_tree(design, worm_shape, wheel_parts, phi1))
