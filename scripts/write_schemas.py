"""Write the JSON Schemas of the input files into ``schemas/`` (``tests/test_schemas.py`` checks
that the committed files are what this writes).

    python scripts/write_schemas.py          # rewrite schemas/*.schema.json
    python scripts/write_schemas.py --check  # exit 1 if a committed file differs
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from rollerworm.geometry.schema import design_schema, space_schema
from rollerworm.tolerance.schema import tolerance_schema

OUT = Path(__file__).resolve().parents[1] / "schemas"
SCHEMAS = {
    "design.schema.json": design_schema,
    "tolerances.schema.json": tolerance_schema,
    "space.schema.json": space_schema,
}


def text(name: str) -> str:
    """The file's content: indented JSON and a final newline."""
    return json.dumps(SCHEMAS[name](), indent=2) + "\n"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args()
    stale = []
    for name in SCHEMAS:
        path = OUT / name
        if args.check:
            if not path.exists() or path.read_text(encoding="utf-8") != text(name):
                stale.append(name)
        else:
            OUT.mkdir(exist_ok=True)
            path.write_text(text(name), encoding="utf-8")
            print(f"wrote {path}")
    if stale:
        print("stale: " + ", ".join(stale) + " (run python scripts/write_schemas.py)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
