"""``rollerworm.show``: the drive in OCP CAD Viewer (VS Code), when ``ocp_vscode`` is installed."""

from __future__ import annotations

from typing import Any

from ..geometry.design import Design
from ..geometry.errors import DesignError
from ..geometry.params import DriveParams

INSTALL = (
    "rollerworm.show needs OCP CAD Viewer: pip install ocp_vscode, and in VS Code the extension "
    "'OCP CAD Viewer' (bernhard-42.ocp-cad-viewer), started before show()"
)


def show(obj: Any, phi1_deg: float = 0.0) -> Any:
    """Send a drive to OCP CAD Viewer.

    Args:
        obj: A :class:`~rollerworm.geometry.params.DriveParams` or resolved
            :class:`~rollerworm.geometry.design.Design` (built here), a
            :class:`~rollerworm.cad.model.DriveModel` (its assembly is shown), or any shape
            ``ocp_vscode.show`` takes (a cadquery or build123d object).
        phi1_deg: Worm angle of an assembly built here, degrees.

    Returns:
        What ``ocp_vscode.show`` returns.

    Raises:
        DesignError: ``ocp_vscode`` is not installed: one line saying how to install it.
    """
    try:
        import ocp_vscode
    except ImportError:
        raise DesignError(INSTALL, None) from None
    from .model import DriveModel, build

    if isinstance(obj, (DriveParams, Design)):
        obj = build(obj, phi1_deg)
    if isinstance(obj, DriveModel):
        obj = obj.assembly
    return ocp_vscode.show(obj)
