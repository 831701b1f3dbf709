"""What people read: ``info`` as an aligned table with units, ``analyze``'s table, the help."""

from __future__ import annotations

import re

import pytest
from conftest import SAMPLE

from rollerworm.cli import main
from rollerworm.cli.info import format_summary
from rollerworm.geometry.params import load_params
from rollerworm.geometry.rules import resolve
from rollerworm.geometry.summary import describe


def test_info_is_an_aligned_table_with_units_and_no_python_reprs(capsys):
    assert main(["info", str(SAMPLE)]) == 0
    lines = capsys.readouterr().out.splitlines()
    summary = describe(resolve(load_params(SAMPLE)))
    assert len(lines) == len(summary)  # one line a key (one warning line: "none")
    column = {re.search(r"\S\s{2,}(\S)", line).start(1) for line in lines}
    assert len(column) == 1  # every value starts in the same column
    text = "\n".join(lines)
    for repr_mark in ("{", "}", "[", "]", "'", "None", "True", "False"):
        assert repr_mark not in text
    by_label = {line[: min(column)].strip(): line[min(column) :] for line in lines}
    assert by_label["worm length"] == f"{summary['worm_length_mm']:.4f} mm"
    assert by_label["roller working length"] == "9.55 .. 16.55 mm"
    assert by_label["rollers in mesh"] == "4 to 5"
    assert by_label["rollers in mesh by flank"] == "A 3 to 4, B 4 to 5"
    assert by_label["split gap"] == "-"
    assert by_label["warnings"] == "none"


def test_info_lists_each_warning_on_its_own_line():
    summary = {"worm_length_mm": 10.0, "warnings": ["first thing", "second thing"]}
    assert format_summary(summary) == [
        "worm length  10 mm",
        "warnings     first thing",
        "             second thing",
    ]


def test_top_level_help_names_every_command_in_plain_text(capsys):
    with pytest.raises(SystemExit):  # argparse's help exits
        main(["--help"])
    out = capsys.readouterr().out
    assert (
        "Commands: info, build, check, analyze, sweep, tca, load, machine, explore, tolerance, "
        "stiffness, probe-plan, inspect, report." in " ".join(out.split())
    )
    assert "``" not in out


def test_a_missing_option_names_the_command_once(capsys):
    assert main(["build", str(SAMPLE)]) == 2
    err = capsys.readouterr().err.strip()
    assert err == "rollerworm: error: build: the following arguments are required: --out"


def test_analyze_prints_full_column_names_with_units(tmp_path, capsys):
    assert main(["analyze", str(SAMPLE), "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[1].split("  ")[0] == "pair"
    for head in (
        "wheel angle (deg)",
        "induced normal curvature (1/mm)",
        "lubrication angle (deg)",
        "relative entrainment velocity (mm/s)",
        "sliding velocity (mm/s)",
    ):
        assert head in out[1]
