"""``rollerworm analyze`` and ``rollerworm sweep``: files, columns, errors, plots, timing."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import pytest

from rollerworm.cli import main
from rollerworm.cli.options import study_values
from rollerworm.export.atomic import atomic_path
from rollerworm.figures.meshing import plot_contact_lines, plot_performance, plot_study
from rollerworm.geometry.errors import DesignError
from rollerworm.geometry.params import load_params
from rollerworm.geometry.performance import analyze_mesh
from rollerworm.geometry.rules import resolve
from rollerworm.geometry.study import run_study

SAMPLE = str(Path(__file__).resolve().parents[1] / "samples" / "paper-a75-z20.toml")
REQUIRED = (
    "pair",
    "phi1_deg",
    "phi2_deg",
    "u_mm",
    "theta_deg",
    "flank",
    "induced_curvature_per_mm",
    "lubrication_angle_deg",
    "entrainment_velocity_mm_s",
    "sliding_velocity_mm_s",
)


def _read(path):
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


@pytest.fixture(scope="module")
def sample_design():
    return resolve(load_params(SAMPLE))


@pytest.mark.parametrize("spin", ["fixed", "rolling"])
def test_analyze_writes_csv_with_finite_values_and_both_plots(tmp_path, spin):
    out = tmp_path / "out"
    assert (
        main(
            ["analyze", SAMPLE, "--out", str(out), "--phi1", "5", "--roller-spin", spin, "--quiet"]
        )
        == 0
    )
    rows = _read(out / "analysis.csv")
    assert rows and set(REQUIRED) <= set(rows[0])
    for row in rows:
        for key in REQUIRED:
            if key != "flank":
                assert math.isfinite(float(row[key])), key
        assert row["flank"] in ("A", "B")
        assert 0.0 <= float(row["lubrication_angle_deg"]) <= 90.0
        assert float(row["phi1_deg"]) == pytest.approx(5.0)
    pairs = sorted({int(r["pair"]) for r in rows})
    assert pairs == list(range(1, len(pairs) + 1))
    # entry is the pair with the most negative wheel angle
    phi2_of = {int(r["pair"]): float(r["phi2_deg"]) for r in rows}
    assert [phi2_of[p] for p in pairs] == sorted(phi2_of.values())
    for name in ("contact_lines.png", "performance.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert sorted(p.name for p in out.iterdir()) == [
        "analysis.csv",
        "contact_lines.png",
        "performance.png",
    ]  # no temporary files left


@pytest.mark.parametrize(
    "argv, name",
    [
        (["--phi1", "nan"], "--phi1"),
        (["--set", "roller_radius=-1"], "roller_radius"),
        (["--roller-spin", "skid"], "--roller-spin"),
    ],
)
def test_analyze_bad_input_exits_2_with_one_line_naming_it(tmp_path, capsys, argv, name):
    assert main(["analyze", SAMPLE, "--out", str(tmp_path / "o"), "--quiet", *argv]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and name in err[0]


def test_analyze_out_that_is_a_file_is_refused(tmp_path, capsys):
    target = tmp_path / "file"
    target.write_text("x")
    assert main(["analyze", SAMPLE, "--out", str(target), "--quiet"]) == 2
    assert "--out" in capsys.readouterr().err


def test_sweep_marks_overlapping_rollers_infeasible_and_plots_only_feasible(tmp_path, capsys):
    out = tmp_path / "sw"
    assert (
        main(["sweep", SAMPLE, "--param", "roller_count", "--values", "20,40", "--out", str(out)])
        == 0
    )
    rows = _read(out / "sweep.csv")
    bad = [r for r in rows if r["value"] == "40"]
    good = [r for r in rows if r["value"] == "20"]
    # Z2 = 40 at a = 75: roller pitch 2 a sin(pi/40) = 11.77 mm < 2R = 14 mm
    assert 2 * 75 * math.sin(math.pi / 40) < 14
    assert len(bad) == 1 and bad[0]["feasible"] == "false" and "collide" in bad[0]["reason"]
    assert good and all(r["feasible"] == "true" for r in good)
    labels = {r["pair_label"] for r in good}
    assert {"entry", "exit"} <= labels
    for r in good:
        assert math.isfinite(float(r["mean_induced_curvature_per_mm"]))
        assert 0 <= float(r["mean_lubrication_angle_deg"]) <= 90
    assert (out / "sweep.png").read_bytes()[:4] == b"\x89PNG"
    assert "infeasible roller_count = 40" in capsys.readouterr().out


@pytest.mark.parametrize("text", ["5:11", "a:b:c", "5:11:0", "11:5:1", "", "5,,6", "1:1e9:1"])
def test_bad_values_syntax_names_values_option(text):
    with pytest.raises(DesignError) as err:
        study_values(text, "roller_radius")
    assert err.value.parameter == "--values"


def test_values_ranges_include_stop_and_integer_keys_need_integers():
    assert study_values("5:11:1", "roller_radius") == (5, 6, 7, 8, 9, 10, 11)
    assert study_values("0.1:0.6:0.1", "throat_coefficient") == (0.1, 0.2, 0.3, 0.4, 0.5, 0.6)
    assert study_values("20, 25,30", "roller_count") == (20, 25, 30)
    with pytest.raises(DesignError) as err:
        study_values("20:21:0.5", "roller_count")
    assert err.value.parameter == "--values"
    with pytest.raises(DesignError) as err:
        study_values("1,2", "hand")
    assert err.value.parameter == "--param"


def test_sweep_cli_bad_values_exits_2(tmp_path, capsys):
    assert (
        main(
            [
                "sweep",
                SAMPLE,
                "--param",
                "roller_radius",
                "--values",
                "5-11",
                "--out",
                str(tmp_path),
                "--quiet",
            ]
        )
        == 2
    )
    assert "--values" in capsys.readouterr().err


def test_roller_radius_sweep_of_the_paper_covers_every_value(tmp_path):
    # its wall time is printed by benchmarks/study_time.py
    assert (
        main(
            [
                "sweep",
                SAMPLE,
                "--param",
                "roller_radius",
                "--values",
                "5:11:1",
                "--out",
                str(tmp_path),
                "--quiet",
            ]
        )
        == 0
    )
    values = {float(r["value"]) for r in _read(tmp_path / "sweep.csv")}
    assert values == {5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0}


def _labels(fig):
    return [(ax.get_xlabel(), ax.get_ylabel(), ax.get_legend()) for ax in fig.axes]


def test_plots_have_unit_labels_and_legends(sample_design):
    analysis = analyze_mesh(sample_design, 0.0)
    perf = _labels(plot_performance(analysis))
    assert len(perf) == 4
    units = sorted(y[y.rfind("(") :] for _, y, _ in perf)
    assert units == ["(1/mm)", "(deg)", "(mm/s)", "(mm/s)"]
    for x, _, legend in perf:
        assert "(mm)" in x and legend is not None and legend.get_texts()
    lines = _labels(plot_contact_lines(sample_design, analysis))
    assert len(lines) == 3
    for x, y, legend in lines:
        assert "(" in x and "(" in y and legend is not None and legend.get_texts()
    # R = 11 with Z2 = 20 collides on the wheel (pitch 23.47 < 2R + 0.2R = 24.2 mm)
    result = run_study(load_params(SAMPLE), "roller_radius", (7.0, 11.0), workers=1)
    assert [p.feasible for p in result.points] == [True, False]
    fig = plot_study(result, "mm")
    for x, y, _ in _labels(fig):
        assert x == "roller_radius (mm)" and y.startswith("mean ")
    assert len(fig.legends) == 1 and fig.legends[0].get_texts()  # one legend for the four axes
    drawn = {float(v) for ax in fig.axes for line in ax.lines for v in line.get_xdata()}
    assert drawn == {7.0}
    assert "infeasible (not plotted): 11" in fig.get_suptitle()


def test_atomic_path_replaces_on_success_and_leaves_nothing_on_error(tmp_path):
    target = tmp_path / "f.csv"
    target.write_text("old")
    with pytest.raises(RuntimeError):
        with atomic_path(target) as tmp:
            tmp.write_text("half")
            raise RuntimeError("boom")
    assert target.read_text() == "old" and [p.name for p in tmp_path.iterdir()] == ["f.csv"]
    with atomic_path(target) as tmp:
        assert tmp.parent == target.parent and tmp.suffix == ".csv"
        tmp.write_text("new")
    assert target.read_text() == "new" and [p.name for p in tmp_path.iterdir()] == ["f.csv"]
