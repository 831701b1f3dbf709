"""The random-design script as a module, and the designs of its 1,000-design run by case.

``benchmarks/runs/fuzz-1000.journal.jsonl`` is the run (seed 2026); a case's design is a
function of the seed and its index alone (``scripts/fuzz_designs.case_values``).
"""

from __future__ import annotations

import importlib.util
from pathlib import Path
from typing import Any

_SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "fuzz_designs.py"
_spec = importlib.util.spec_from_file_location("fuzz_designs", _SCRIPT)
assert _spec is not None and _spec.loader is not None
fuzz = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(fuzz)

RUN_SEED = 2026


def run_case(index: int) -> dict[str, Any]:
    """The configuration keys of case ``index`` of the 1,000-design run."""
    return fuzz.case_values(RUN_SEED, index)
