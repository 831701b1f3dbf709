"""Is the OCP on disk the one cadquery was installed with? A check that imports no CAD package.

``cadquery-ocp`` (cadquery's OCP, with VTK) and ``cadquery-ocp-novtk`` (build123d's, without)
install the same files under ``OCP/``; whichever pip unpacks last wins (build123d issue #1337).
When the no-VTK build wins, ``import cadquery`` fails deep inside OCP. The check compares the
size of cadquery-ocp's extension module with the size its wheel's RECORD lists, so it costs a
few file lookups and runs before any command that builds solids.
"""

from __future__ import annotations

import importlib.metadata as md
from pathlib import Path

SHIM = "packaging/ocp-novtk-shim"  # in rollerworm's repository


def _dist(name: str, path):
    found = list(md.distributions(name=name, **({} if path is None else {"path": path})))
    return found[0] if found else None


def ocp_problem(path: list[str] | None = None) -> str | None:
    """One line saying what is wrong with the installed OCP and how to repair it, or ``None``.

    Args:
        path: Folders to look in (``sys.path`` when ``None``).
    """
    ocp = _dist("cadquery-ocp", path)
    if ocp is None:
        return None  # another OCP provider (e.g. conda's ocp): nothing to compare
    overwritten = []
    for entry in ocp.files or ():
        if entry.parts[0] == "OCP" and entry.name.startswith("OCP.") and entry.size:
            local = Path(ocp.locate_file(entry))
            if not local.is_file() or local.stat().st_size != entry.size:
                overwritten.append(str(entry))
    if not overwritten:
        return None
    other = _dist("cadquery-ocp-novtk", path)
    culprit = (
        f"cadquery-ocp-novtk {other.version} (build123d's OCP, build123d issue #1337)"
        if other is not None
        else "another package"
    )
    return (
        f"the OCP of cadquery-ocp {ocp.version} was overwritten by {culprit}, so cadquery "
        f"cannot load; repair: pip uninstall -y cadquery-ocp-novtk && pip install "
        f"--force-reinstall --no-deps cadquery-ocp=={ocp.version} && pip install "
        f"./{SHIM} (from rollerworm's repository; it lets build123d use cadquery-ocp)"
    )
