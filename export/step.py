"""STEP (AP214) files of a shape or an assembly, written atomically by the kernel layer
(:mod:`rollerworm.cad.step_io`)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from .atomic import atomic_path

# ``step_io`` is imported inside the writers: it loads OCP (1 s), and ``rollerworm build``
# resolves the design on its other core while OCP loads (:mod:`rollerworm.pipelines.build`)


def write_step_shape(target: Path, shape: Any, name: str) -> None:
    """Write one shape to STEP (AP214) as the single product ``name``, in its part colour."""
    from ..cad import step_io

    with atomic_path(target) as tmp:
        step_io.write_part_step(tmp, shape, name)


def write_assembly(target: Path, assembly: Any) -> None:
    """Write an assembly to STEP (AP214), every part and instance named.

    Args:
        target: The file.
        assembly: A :class:`~rollerworm.cad.assembly.Node` tree (``DriveModel.wheel_tree``,
            ``assembly_tree``) or a cadquery ``Assembly`` (``DriveModel.wheel``, ``assembly``).
    """
    from ..cad import step_io

    with atomic_path(target) as tmp:
        step_io.write_assembly_step(tmp, assembly)
