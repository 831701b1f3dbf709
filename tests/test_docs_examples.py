"""The documentation's worked examples cannot rot: each committed ``docs/examples/<id>.txt``
(written by ``scripts/docs_examples.py``, included by the pages) must be what the command prints
today, word for word and number for number at the digits it prints.

The cheap examples (``info``, ``tca --json`` at 36 steps, ``analyze``, every ``--help``) run in
the default set; the expensive ones (``check``, ``build``, ``load``, ``machine``, ``sweep``,
``explore``, ``tca`` at 360 steps) with ``pytest -m proof``. When an output changes on purpose,
run ``python scripts/docs_examples.py`` and commit the rewritten files.
"""

from __future__ import annotations

import importlib.util
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _load_script():
    spec = importlib.util.spec_from_file_location(
        "docs_examples", ROOT / "scripts" / "docs_examples.py"
    )
    module = importlib.util.module_from_spec(spec)
    sys.modules["docs_examples"] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


docs_examples = _load_script()


@pytest.mark.parametrize(
    "example",
    [
        pytest.param(example, id=example.id, marks=[pytest.mark.proof] if example.proof else [])
        for example in docs_examples.EXAMPLES
    ],
)
def test_the_committed_output_is_what_the_command_prints(example):
    path = docs_examples.example_path(example)
    assert path.exists(), f"{path} missing: run python scripts/docs_examples.py {example.id}"
    fresh = docs_examples.run_example(example)
    problems = docs_examples.compare(path.read_text(), fresh)
    assert not problems, (
        f"{path.name} no longer matches `{docs_examples.command_line(example)}` "
        f"(run python scripts/docs_examples.py {example.id}):\n" + "\n".join(problems)
    )


def test_a_changed_digit_is_found():
    committed = docs_examples.example_path(docs_examples.BY_ID["info"]).read_text()
    assert docs_examples.compare(committed, committed) == []
    changed = committed.replace("1.9598 mm", "1.9599 mm")
    assert changed != committed
    problems = docs_examples.compare(committed, changed)
    assert len(problems) == 1 and "1.9598" in problems[0] and "1.9599" in problems[0]


def test_numbers_compare_at_their_printed_digits():
    compare = docs_examples.compare
    assert compare("backlash 0.12834 arcsec", "backlash 0.128344 arcsec") == []  # rounds to it
    assert compare("backlash 0.12834 arcsec", "backlash 0.12835 arcsec")  # a printed digit
    assert compare("4 to 5", "4 to 6")
    assert compare("min -0.0000", "min 0.0000") == []  # the sign of a rounded zero
    assert compare("2.201e-06 mm", "2.2014e-06 mm") == []
    assert compare("2.201e-06 mm", "2.202e-06 mm")
    # a full repr (--json) is compared at 10 significant digits
    assert compare('"min": -21.85052897721603', '"min": -21.8505289772') == []
    assert compare('"min": -21.85052897721603', '"min": -21.85052897751603') == []  # 11th digit
    assert compare('"min": -21.85052897721603', '"min": -21.85052907721603')  # 8th digit


def test_words_must_match_and_blank_runs_do_not_count():
    compare = docs_examples.compare
    assert compare("jammed           yes", "jammed yes") == []  # a column that widened
    assert compare("jammed yes", "jammed no")
    assert compare("rollers in mesh 4 to 5", "rollers in mesh 4 to 5 extra")
    assert compare("paper-a75-z20.toml", "paper-a76-z20.toml")  # digits inside a word are words


def test_timings_and_ports_are_masked():
    mask = docs_examples.mask
    assert (
        mask("wrote 10 files to out/build in 10.6 s (worm 48764.9 mm^3)")
        == "wrote 10 files to out/build in <t> s (worm 48764.9 mm^3)"
    )
    assert (
        mask("16 trials on 2 workers (tcp://127.0.0.1:42039)")
        == "16 trials on 2 workers (tcp://127.0.0.1:<port>)"
    )


def test_every_page_includes_only_examples_that_exist_and_every_example_is_shown():
    included = set()
    for page in (ROOT / "docs").rglob("*.md"):
        included |= set(re.findall(r'--8<-- "docs/examples/([\w-]+)\.txt"', page.read_text()))
    ids = set(docs_examples.BY_ID)
    assert included <= ids, f"pages include unknown examples: {sorted(included - ids)}"
    assert ids <= included, f"examples no page shows: {sorted(ids - included)}"


def test_a_full_repr_is_compared_at_ten_digits_and_its_round_off():
    compare = docs_examples.compare
    assert compare("12.929707120773877", "12.929707120759563") == []  # 1e-12 relative
    assert compare("12.929707120773877", "12.929707130773877")  # the 10th digit
    # a peak-to-peak: two CPUs' round-off (3.8e-10 absolute) passes, 2e-9 does not
    assert compare("0.27783947654744434", "0.2778394761695937") == []
    assert compare("0.27783947654744434", "0.27783947854744434")
