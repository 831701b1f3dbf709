"""``rollerworm-hook [CHECK OPTIONS] FILE ...``: the pre-commit hook (``.pre-commit-hooks.yaml``).

pre-commit passes the TOML files a commit changes. Each is sorted by its taplo ``#:schema``
directive (``design``, ``tolerances`` or ``space`` schema of rollerworm), or, without one, by
its keys (every key a design key and the required ones set: a design file); any other TOML
(``pyproject.toml``) is left alone. Every rollerworm file is read by the project's own loader,
which enforces what its JSON Schema states (``tests/test_schemas.py`` holds the two to the same
verdicts); a design file is then checked by ``rollerworm check`` with the options given before
the files (``--steps``, ``--error``, ``--max-backlash-arcsec``, ``--tolerance``), against
the worm STEP beside it when there is one (``drive.toml`` and ``drive.step``: the worm sent to the
shop must still fit the design), else against the worm it builds. Exit 0 when every file
passes, 1 when a check fails or a file is refused, each file's verdict on its own line.
"""

from __future__ import annotations

import sys
import tomllib
from pathlib import Path

SCHEMA_KINDS = ("design", "tolerances", "space")
# the options of `rollerworm check` the hook passes on, and whether each takes a value
PASSED = {
    "--steps": True,
    "--error": True,
    "--max-backlash-arcsec": True,
    "--tolerance": True,
    "--phase-error-arcsec": True,
}


def file_kind(path: Path) -> str | None:
    """``design``, ``tolerances``, ``space`` or ``None`` (not a rollerworm file)."""
    from ..geometry.params import REQUIRED_KEYS, DriveParams

    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return None
    first = text.lstrip().splitlines()[0] if text.strip() else ""
    if first.startswith("#:schema"):
        for kind in SCHEMA_KINDS:
            if first.rstrip().endswith(f"{kind}.schema.json"):
                return kind
        return None
    try:
        keys = set(tomllib.loads(text))
    except tomllib.TOMLDecodeError:
        return None
    if keys and keys <= set(DriveParams.keys()) and set(REQUIRED_KEYS) <= keys:
        return "design"
    return None


def _split(argv: list[str]) -> tuple[list[str], list[str]]:
    """``(check options, files)``."""
    options, files = [], []
    k = 0
    while k < len(argv):
        arg = argv[k]
        name = arg.split("=", 1)[0]
        if name in PASSED:
            options.append(arg)
            if PASSED[name] and "=" not in arg and k + 1 < len(argv):
                options.append(argv[k + 1])
                k += 1
        else:
            files.append(arg)
        k += 1
    return options, files


def _load(kind: str, path: Path) -> None:
    from ..exploration.space import load_space
    from ..geometry.params import load_params
    from ..tolerance.spec import load_tolerances

    if kind == "design":
        load_params(path)
    elif kind == "tolerances":
        load_tolerances(path)
    else:
        load_space(path, _base())


def _base():
    """A complete design to read a space file against (each key's own range is what counts)."""
    from ..geometry.params import params_from_mapping

    return params_from_mapping({"centre_distance": 75.0, "roller_count": 20, "roller_radius": 7.0})


def main(argv: list[str] | None = None) -> int:
    """The hook: returns 0 when every rollerworm file passes, else 1."""
    from ..geometry.errors import RollerwormError
    from . import main as rollerworm

    options, files = _split(list(sys.argv[1:] if argv is None else argv))
    failed = 0
    for name in files:
        path = Path(name)
        kind = file_kind(path)
        if kind is None:
            continue
        try:
            _load(kind, path)
        except RollerwormError as exc:
            print(f"{name}: refused: {exc}")
            failed += 1
            continue
        if kind != "design":
            print(f"{name}: {kind} file valid")
            continue
        worm = next((w for w in (path.with_suffix(".step"), path.with_suffix(".stp"))
                     if w.exists()), None)  # fmt: skip
        argv_check = ["check", name, "--quiet", *options]
        if worm is not None:
            argv_check += ["--worm", str(worm)]
        print(f"{name}: rollerworm {' '.join(argv_check)}", flush=True)
        code = rollerworm(argv_check)
        sys.stdout.flush()
        if code != 0:
            print(f"{name}: check failed (exit {code})")
            failed += 1
        else:
            print(f"{name}: check passed")
    return 1 if failed else 0


def console() -> None:
    """Console script ``rollerworm-hook``."""
    sys.exit(main())
