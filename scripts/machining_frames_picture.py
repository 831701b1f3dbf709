"""Draw the README's picture of the machine set-up of ``rollerworm machine``.

Run: python scripts/machining_frames_picture.py [--out docs/machining-frames.png]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import rollerworm
from rollerworm.pipelines.machine import write_machine_frames

ROOT = Path(__file__).resolve().parents[1]

if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "docs" / "machining-frames.png"))
    args = parser.parse_args()
    design = rollerworm.resolve(rollerworm.load_params(ROOT / "samples" / "paper-a75-z20.toml"))
    print(write_machine_frames(args.out, design))
