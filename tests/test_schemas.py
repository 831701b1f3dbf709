"""The input files' JSON Schemas: written from the code's tables (no drift), carried by every
sample (taplo's ``#:schema``), and judged by check-jsonschema (the real tool) as the project's
own loaders judge the same files: a valid file passes both, a bad one fails both."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from rollerworm.exploration.space import load_space
from rollerworm.geometry.errors import DesignError
from rollerworm.geometry.params import DriveParams, load_params
from rollerworm.geometry.schema import design_schema, space_schema
from rollerworm.tolerance.schema import tolerance_schema
from rollerworm.tolerance.spec import load_tolerances

ROOT = Path(__file__).resolve().parents[1]
SCHEMAS = ROOT / "schemas"
CHECK = [str(Path(sys.executable).parent / "check-jsonschema")]
KINDS = {
    "design": (design_schema, ("a110-z30-r9", "left-hand", "paper-a75-z20", "split", "z1-2")),
    "tolerances": (
        tolerance_schema,
        ("tolerances-a75-z20", "tolerances-a75-z20-undersize", "tolerances-split"),
    ),  # fmt: skip
    "space": (space_schema, ("explore-a75-z20",)),
}
GOOD = "centre_distance = 75.0\nroller_count = 20\nroller_radius = 7.0\n"


def _validate(kind: str, *files: Path) -> subprocess.CompletedProcess:
    schema = SCHEMAS / f"{kind}.schema.json"
    return subprocess.run(
        [*CHECK, "--schemafile", str(schema), *map(str, files)], capture_output=True, text=True
    )


@pytest.mark.parametrize("kind", KINDS)
def test_the_committed_schema_is_what_the_code_writes(kind):
    written = json.loads((SCHEMAS / f"{kind}.schema.json").read_text(encoding="utf-8"))
    assert written == KINDS[kind][0](), "stale: run python scripts/write_schemas.py"


def test_the_design_schema_has_every_key_with_its_unit_and_range():
    props = design_schema()["properties"]
    assert list(props) == list(DriveParams.keys())
    assert props["roller_radius"]["exclusiveMinimum"] == 0.0
    assert props["roller_radius"]["x-unit"] == "mm"
    assert props["layout"]["enum"] == ["single", "split"]
    assert props["worm_starts"] == {**props["worm_starts"], "type": "integer", "default": 1}
    assert all(p["description"] for p in props.values())


@pytest.mark.parametrize("kind", KINDS)
def test_every_sample_names_its_schema_and_passes_it(kind):
    files = [ROOT / "samples" / f"{name}.toml" for name in KINDS[kind][1]]
    for f in files:
        assert f.read_text().splitlines()[0] == f"#:schema ../schemas/{kind}.schema.json"
    proc = _validate(kind, *files)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def _each_fails(kind: str, tmp_path: Path, cases: dict[str, str], load) -> None:
    """Every case fails the schema (one check-jsonschema run: each file is named in its
    report) and the project's own loader."""
    files = {}
    for k, (case, text) in enumerate(cases.items()):
        files[case] = tmp_path / f"bad{k}.toml"
        files[case].write_text(text)
    proc = _validate(kind, *files.values())
    assert proc.returncode == 1
    report = proc.stdout + proc.stderr
    for case, path in files.items():
        assert f"{path}::" in report, case
        with pytest.raises(DesignError):
            load(path)


BAD_DESIGNS = {
    "unknown key": GOOD + "roller_radious = 7.5\n",
    "out of range": GOOD.replace("roller_count = 20", "roller_count = 2"),
    "zero radius": GOOD.replace("7.0", "0.0"),
    "wrong type": GOOD.replace("75.0", '"75"'),
    "bad choice": GOOD + 'layout = "triple"\n',
    "a float count": GOOD.replace("roller_count = 20", "roller_count = 20.5"),
    "missing key": "centre_distance = 75.0\nroller_count = 20\n",
}
BAD_TOLERANCES = {
    "unknown error": "centre_distanse = {tolerance = 0.01}\n",
    "per roller on a scalar error": "centre_distance = {tolerance = 0.01, per_roller = true}\n",
    "negative band": "worm_axial = {tolerance = -0.01}\n",
    "band beyond the range": "shaft_angle = {tolerance = 61}\n",
    "no band": 'roller_radius = {distribution = "uniform"}\n',
    "bad distribution": 'roller_radius = {tolerance = 0.002, distribution = "flat"}\n',
}
BAD_SPACES = {
    "unknown key": "roller_radious = [5.0, 9.0]\n",
    "end out of range": "roller_count = [2, 30]\n",
    "three ends": "roller_radius = [5.0, 7.0, 9.0]\n",
    "bad choice": 'layout = {choices = ["single", "triple"]}\n',
    "a range of a choice key": 'hand = ["left", "right"]\n',
}


def test_a_good_design_passes_and_every_bad_one_fails_the_schema_and_the_loader(tmp_path):
    good = tmp_path / "good.toml"
    good.write_text(GOOD)  # the test can fail: a good file passes both
    assert _validate("design", good).returncode == 0
    load_params(good)
    _each_fails("design", tmp_path, BAD_DESIGNS, load_params)


def test_every_bad_tolerance_file_fails_the_schema_and_the_loader(tmp_path):
    _each_fails("tolerances", tmp_path, BAD_TOLERANCES, load_tolerances)


def test_every_bad_space_file_fails_the_schema_and_the_loader(tmp_path):
    base = load_params(ROOT / "samples" / "paper-a75-z20.toml")
    _each_fails("space", tmp_path, BAD_SPACES, lambda path: load_space(path, base))
