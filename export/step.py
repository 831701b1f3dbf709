"""STEP (AP214) files of a shape or an assembly, written atomically by the kernel layer
(:mod:`rollerworm.cad.step_io`)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from ..cad import step_io
from .atomic import atomic_path


def write_step_shape(target: Path, shape: Any, name: str) -> None:
    """Write one shape to STEP (AP214) as the single product ``name``, in its part colour."""
    with atomic_path(target) as tmp:
        step_io.write_part_step(tmp, shape, name)


def write_assembly(target: Path, assembly: Any) -> None:
    """Write an assembly to STEP (AP214), every part and instance named.

    Args:
        target: The file.
        assembly: A :class:`~rollerworm.cad.assembly.Node` tree (``DriveModel.wheel_tree``,
            ``assembly_tree``) or a cadquery ``Assembly`` (``DriveModel.wheel``, ``assembly``).
    """
    with atomic_path(target) as tmp:
        step_io.write_assembly_step(tmp, assembly)
