"""Bad input at the command line: exit 2, one line naming the problem, nothing written.

Each row runs one command (``info``, ``build``, ``analyze``, ``sweep``, ``check``) in-process
through :func:`rollerworm.cli.main` with a malformed design file, a bad ``--set`` or a bad
option. Every row must:

* return exit code 2;
* print exactly one line on stderr, ``rollerworm: error: ...``, naming the parameter or
  option (or the file) at fault, and nothing on stdout;
* create nothing: the ``--out`` folder of the row does not exist afterwards (every input,
  the design included, is validated before the folder is made).

A few rows run again as a subprocess to prove no traceback reaches the terminal.
(:mod:`tests.test_params` covers the design-rule errors at the API level; these rows are
about the commands.)
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from conftest import SAMPLE

from rollerworm.cli import main
from rollerworm.cli.options import PHI1_LIMIT_DEG, phi1_deg

GOOD = SAMPLE.read_text(encoding="utf-8")
_REQUIRED = "centre_distance = 75.0\nroller_count = 20\nroller_radius = 7.0\n"

# name -> contents of a design file written for the test (bytes are written as they are)
CONFIGS = {
    "malformed": "centre_distance = = 75\n",
    "unclosed": 'hand = "right\n' + _REQUIRED,
    "duplicate": _REQUIRED + "roller_count = 21\n",
    "table": "[drive]\n" + _REQUIRED,
    "empty": "",
    "no_radius": "centre_distance = 75.0\nroller_count = 20\n",
    "no_count": "centre_distance = 75.0\nroller_radius = 7.0\n",
    "misspelt": _REQUIRED + "roller_radious = 7.5\n",
    "a_string": _REQUIRED.replace("75.0", '"75"'),
    "r_array": _REQUIRED.replace("7.0", "[7.0]"),
    "r_nan": _REQUIRED.replace("7.0", "nan"),
    "a_inf": _REQUIRED.replace("75.0", "inf"),
    "a_zero": _REQUIRED.replace("75.0", "0"),
    "r_negative": _REQUIRED.replace("7.0", "-7.0"),
    "z2_fraction": _REQUIRED.replace("20", "20.5"),
    "z2_string": _REQUIRED.replace("20", '"20"'),
    "z2_bool": _REQUIRED.replace("20", "true"),
    "z2_date": _REQUIRED.replace("20", "1979-05-27"),
    "z1_zero": _REQUIRED + "worm_starts = 0\n",
    "hand_number": _REQUIRED + "hand = 1\n",
    "latin1": ("# Radius \xb5m\n" + _REQUIRED).encode("latin-1"),
}

BIG = "1" + "0" * 400  # an integer no float can hold

# (id, argv; placeholders: {sample}, {cfg:NAME}, {out}, {blocker}, {dir}, {missing},
#  {garbage_stl}, {garbage_step}; the text the one stderr line must contain)
ROWS = [
    # --- the design file, whichever command reads it
    ("info-missing-file", ["info", "{missing}"], "does not exist"),
    ("build-missing-file", ["build", "{missing}", "--out", "{out}"], "does not exist"),
    ("check-missing-file", ["check", "{missing}"], "does not exist"),
    ("info-config-is-a-folder", ["info", "{dir}"], "cannot be read"),
    ("info-malformed-toml", ["info", "{cfg:malformed}"], "not valid TOML"),
    ("analyze-malformed-toml", ["analyze", "{cfg:malformed}", "--out", "{out}"], "not valid TOML"),
    ("info-unclosed-string", ["info", "{cfg:unclosed}"], "not valid TOML"),
    ("info-duplicate-key", ["info", "{cfg:duplicate}"], "not valid TOML"),
    ("info-not-utf8", ["info", "{cfg:latin1}"], "cannot be read"),
    ("info-toml-table", ["info", "{cfg:table}"], "tables"),
    ("info-empty-file", ["info", "{cfg:empty}"], "centre_distance"),
    ("info-missing-roller-radius", ["info", "{cfg:no_radius}"], "roller_radius"),
    (
        "sweep-missing-roller-count",
        [
            "sweep",
            "{cfg:no_count}",
            "--param",
            "roller_radius",
            "--values",
            "5:7:1",
            "--out",
            "{out}",
        ],
        "roller_count",
    ),
    ("info-unknown-key", ["info", "{cfg:misspelt}"], "roller_radious"),
    ("info-string-for-number", ["info", "{cfg:a_string}"], "centre_distance"),
    ("info-array-for-number", ["info", "{cfg:r_array}"], "roller_radius"),
    ("info-nan-radius", ["info", "{cfg:r_nan}"], "roller_radius"),
    ("info-inf-centre-distance", ["info", "{cfg:a_inf}"], "centre_distance"),
    ("info-zero-centre-distance", ["info", "{cfg:a_zero}"], "centre_distance"),
    ("build-negative-radius", ["build", "{cfg:r_negative}", "--out", "{out}"], "roller_radius"),
    ("info-z2-not-integer", ["info", "{cfg:z2_fraction}"], "roller_count"),
    ("build-z2-not-integer", ["build", "{cfg:z2_fraction}", "--out", "{out}"], "roller_count"),
    ("info-z2-string", ["info", "{cfg:z2_string}"], "roller_count"),
    ("info-z2-bool", ["info", "{cfg:z2_bool}"], "roller_count"),
    ("info-z2-date", ["info", "{cfg:z2_date}"], "roller_count"),
    ("info-zero-starts", ["info", "{cfg:z1_zero}"], "worm_starts"),
    ("info-hand-number", ["info", "{cfg:hand_number}"], "hand"),
    # --- --set overrides
    ("info-set-without-equals", ["info", "{sample}", "--set", "roller_radius"], "--set"),
    ("info-set-empty-value", ["info", "{sample}", "--set", "roller_radius="], "roller_radius"),
    (
        "info-set-huge-float-key",
        ["info", "{sample}", "--set", f"centre_distance={BIG}"],
        "centre_distance",
    ),
    ("info-set-huge-int-key", ["info", "{sample}", "--set", f"roller_count={BIG}"], "roller_count"),
    (
        "info-set-minus-inf-count",
        ["info", "{sample}", "--set", "roller_count=-inf"],
        "roller_count",
    ),
    ("info-set-negative-length", ["info", "{sample}", "--set", "worm_length=-10"], "worm_length"),
    (
        "build-colliding-rollers",
        ["build", "{sample}", "--out", "{out}", "--set", "roller_radius=12"],
        "roller_radius",
    ),
    (
        "analyze-colliding-rollers",
        ["analyze", "{sample}", "--out", "{out}", "--set", "roller_radius=12"],
        "roller_radius",
    ),
    # --- command line shape
    ("no-command", [], "command"),
    ("unknown-command", ["frobnicate", "{sample}"], "frobnicate"),
    ("info-no-config", ["info"], "config"),
    ("build-no-out", ["build", "{sample}"], "--out"),
    ("sweep-no-param", ["sweep", "{sample}", "--values", "5:7:1", "--out", "{out}"], "--param"),
    # --- build options
    ("build-phi1-past-360", ["build", "{sample}", "--out", "{out}", "--phi1", "400"], "--phi1"),
    (
        "build-phi1-below-minus-360",
        ["build", "{sample}", "--out", "{out}", "--phi1", "-360.5"],
        "--phi1",
    ),
    ("build-phi1-nan", ["build", "{sample}", "--out", "{out}", "--phi1", "nan"], "--phi1"),
    ("build-phi1-inf", ["build", "{sample}", "--out", "{out}", "--phi1", "inf"], "--phi1"),
    ("build-phi1-not-a-number", ["build", "{sample}", "--out", "{out}", "--phi1", "ten"], "--phi1"),
    (
        "build-negative-stl-tolerance",
        ["build", "{sample}", "--out", "{out}", "--stl-tolerance", "-0.01"],
        "--stl-tolerance",
    ),
    (
        "build-nan-stl-tolerance",
        ["build", "{sample}", "--out", "{out}", "--stl-tolerance", "nan"],
        "--stl-tolerance",
    ),
    (
        "build-unknown-format",
        ["build", "{sample}", "--out", "{out}", "--formats", "step,obj"],
        "--formats",
    ),
    ("build-no-format", ["build", "{sample}", "--out", "{out}", "--formats", ","], "--formats"),
    ("build-out-under-a-file", ["build", "{sample}", "--out", "{blocker}/sub"], "--out"),
    ("build-out-is-a-file", ["build", "{sample}", "--out", "{blocker}"], "--out"),
    # --- analyze options
    ("analyze-phi1-past-360", ["analyze", "{sample}", "--out", "{out}", "--phi1", "400"], "--phi1"),
    (
        "analyze-phi1-minus-inf",
        ["analyze", "{sample}", "--out", "{out}", "--phi1", "-inf"],
        "--phi1",
    ),
    (
        "analyze-unknown-roller-spin",
        ["analyze", "{sample}", "--out", "{out}", "--roller-spin", "skid"],
        "--roller-spin",
    ),
    ("analyze-out-under-a-file", ["analyze", "{sample}", "--out", "{blocker}/sub/deeper"], "--out"),
    # --- sweep options
    (
        "sweep-unknown-param",
        ["sweep", "{sample}", "--param", "roller_radious", "--values", "5:7:1", "--out", "{out}"],
        "--param",
    ),
    (
        "sweep-text-param",
        ["sweep", "{sample}", "--param", "hand", "--values", "1,2", "--out", "{out}"],
        "--param",
    ),
    (
        "sweep-values-two-fields",
        ["sweep", "{sample}", "--param", "roller_radius", "--values", "5:11", "--out", "{out}"],
        "--values",
    ),
    (
        "sweep-values-not-numbers",
        ["sweep", "{sample}", "--param", "roller_radius", "--values", "a,b", "--out", "{out}"],
        "--values",
    ),
    (
        "sweep-values-descending",
        ["sweep", "{sample}", "--param", "roller_radius", "--values", "11:5:1", "--out", "{out}"],
        "--values",
    ),
    (
        "sweep-values-zero-step",
        ["sweep", "{sample}", "--param", "roller_radius", "--values", "5:11:0", "--out", "{out}"],
        "--values",
    ),
    (
        "sweep-values-empty",
        ["sweep", "{sample}", "--param", "roller_radius", "--values", "", "--out", "{out}"],
        "--values",
    ),
    (
        "sweep-values-nan",
        ["sweep", "{sample}", "--param", "roller_radius", "--values", "5,nan", "--out", "{out}"],
        "--values",
    ),
    (
        "sweep-values-too-many",
        ["sweep", "{sample}", "--param", "roller_radius", "--values", "1:1e9:1", "--out", "{out}"],
        "--values",
    ),
    (
        "sweep-fractional-roller-count",
        ["sweep", "{sample}", "--param", "roller_count", "--values", "20:21:0.5", "--out", "{out}"],
        "--values",
    ),
    (
        "sweep-phi1-past-360",
        [
            "sweep",
            "{sample}",
            "--param",
            "roller_radius",
            "--values",
            "5:7:1",
            "--out",
            "{out}",
            "--phi1",
            "720",
        ],
        "--phi1",
    ),
    (
        "sweep-out-under-a-file",
        [
            "sweep",
            "{sample}",
            "--param",
            "roller_radius",
            "--values",
            "5:7:1",
            "--out",
            "{blocker}/sub",
        ],
        "--out",
    ),
    # --- check options
    ("check-zero-steps", ["check", "{sample}", "--steps", "0"], "--steps"),
    ("check-negative-steps", ["check", "{sample}", "--steps", "-5"], "--steps"),
    ("check-fractional-steps", ["check", "{sample}", "--steps", "2.5"], "--steps"),
    ("check-too-many-steps", ["check", "{sample}", "--steps", "1000000000"], "--steps"),
    ("check-zero-tolerance", ["check", "{sample}", "--tolerance", "0"], "--tolerance"),
    ("check-negative-tolerance", ["check", "{sample}", "--tolerance", "-0.01"], "--tolerance"),
    ("check-nan-tolerance", ["check", "{sample}", "--tolerance", "nan"], "--tolerance"),
    (
        "check-negative-backlash-limit",
        ["check", "{sample}", "--max-backlash-arcsec", "-1"],
        "--max-backlash-arcsec",
    ),
    (
        "check-inf-backlash-limit",
        ["check", "{sample}", "--max-backlash-arcsec", "inf"],
        "--max-backlash-arcsec",
    ),
    (
        "check-nan-phase-error",
        ["check", "{sample}", "--phase-error-arcsec", "nan"],
        "--phase-error-arcsec",
    ),
    ("check-missing-worm", ["check", "{sample}", "--worm", "{missing}.stl"], "--worm"),
    ("check-worm-is-a-folder", ["check", "{sample}", "--worm", "{dir}"], "--worm"),
    ("check-worm-garbage-stl", ["check", "{sample}", "--worm", "{garbage_stl}"], "worm"),
    ("check-worm-garbage-step", ["check", "{sample}", "--worm", "{garbage_step}"], "worm"),
    (
        "check-colliding-rollers",
        ["check", "{sample}", "--set", "roller_radius=12"],
        "roller_radius",
    ),
    # --- report options
    ("report-no-out", ["report", "{sample}"], "--out"),
    (
        "report-torque-without-speed",
        ["report", "{sample}", "--out", "{out}", "--torque", "5"],
        "--speed",
    ),
    (
        "report-speed-without-torque",
        ["report", "{sample}", "--out", "{out}", "--speed", "30"],
        "--torque",
    ),
    (
        "report-negative-torque",
        ["report", "{sample}", "--out", "{out}", "--torque", "-5", "--speed", "30"],
        "--torque",
    ),
    (
        "report-nan-speed",
        ["report", "{sample}", "--out", "{out}", "--torque", "5", "--speed", "nan"],
        "--speed",
    ),
    (
        "report-samples-without-file",
        ["report", "{sample}", "--out", "{out}", "--samples", "9"],
        "--samples",
    ),
    (
        "report-missing-tolerances",
        ["report", "{sample}", "--out", "{out}", "--tolerances", "{missing}"],
        "does not exist",
    ),
    (
        "report-zero-samples",
        ["report", "{sample}", "--out", "{out}", "--tolerances", "{sample}", "--samples", "0"],
        "samples",
    ),
    (
        "report-unknown-error",
        ["report", "{sample}", "--out", "{out}", "--error", "wobble=1"],
        "wobble",
    ),
    (
        "report-colliding-rollers",
        ["report", "{sample}", "--out", "{out}", "--set", "roller_radius=12"],
        "roller_radius",
    ),
]

# rows run again as a subprocess: one per command, and the cases most likely to escape
SUBPROCESS_ROWS = [
    "info-set-huge-float-key",
    "build-phi1-past-360",
    "analyze-out-under-a-file",
    "sweep-values-two-fields",
    "check-zero-steps",
    "check-worm-garbage-step",
    "report-torque-without-speed",
]


@pytest.fixture
def place(tmp_path):
    """Write the row inputs under ``tmp_path``; return a function that fills an argv."""
    cfg_dir = tmp_path / "configs"
    cfg_dir.mkdir()
    for name, text in CONFIGS.items():
        target = cfg_dir / f"{name}.toml"
        if isinstance(text, bytes):
            target.write_bytes(text)
        else:
            target.write_text(text, encoding="utf-8")
    blocker = tmp_path / "blocker"
    blocker.write_text("x")
    (tmp_path / "garbage.stl").write_text("this is not a mesh\n")
    (tmp_path / "garbage.step").write_text("ISO-10303-21;\nnot really\n")
    names = dict(
        sample=str(SAMPLE),
        out=str(tmp_path / "out"),
        blocker=str(blocker),
        dir=str(cfg_dir),
        missing=str(tmp_path / "no-such-design.toml"),
        garbage_stl=str(tmp_path / "garbage.stl"),
        garbage_step=str(tmp_path / "garbage.step"),
    )

    def fill(argv):
        out = []
        for arg in argv:
            if arg.startswith("{cfg:"):
                out.append(str(cfg_dir / f"{arg[5:-1]}.toml"))
            else:
                out.append(arg.format(**names))
        return out

    fill.tmp = tmp_path
    return fill


def _assert_clean_refusal(code, stdout, stderr, word, tmp):
    assert code == 2
    lines = stderr.strip().splitlines()
    assert len(lines) == 1, stderr
    assert lines[0].startswith("rollerworm: error: ")
    assert word in lines[0]
    assert "Traceback" not in stderr
    assert stdout == ""
    assert not (tmp / "out").exists()  # nothing was created
    assert (tmp / "blocker").read_text() == "x"  # and nothing in the way was touched


@pytest.mark.parametrize("argv, word", [r[1:] for r in ROWS], ids=[r[0] for r in ROWS])
def test_bad_input_exits_2_with_one_line_naming_it_and_writes_nothing(place, capsys, argv, word):
    code = main(place(argv))
    captured = capsys.readouterr()
    _assert_clean_refusal(code, captured.out, captured.err, word, place.tmp)


@pytest.mark.parametrize("row", SUBPROCESS_ROWS)
def test_bad_input_in_a_real_process_prints_no_traceback(place, row):
    _, argv, word = next(r for r in ROWS if r[0] == row)
    res = subprocess.run(
        [sys.executable, "-m", "rollerworm.cli", *place(argv)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    _assert_clean_refusal(res.returncode, res.stdout, res.stderr, word, place.tmp)


def test_table_covers_every_command_with_at_least_thirty_rows():
    commands = {r[1][0] for r in ROWS if r[1]}
    assert {"info", "build", "analyze", "sweep", "check"} <= commands
    assert len(ROWS) >= 30
    assert len({r[0] for r in ROWS}) == len(ROWS)


def test_phi1_accepts_one_full_turn_either_way_and_nothing_beyond():
    assert PHI1_LIMIT_DEG == 360
    for ok in (-360, -359.9, 0, 12.5, 360):
        assert phi1_deg(ok) == ok
    for bad in (-360.001, 360.001, 400, 1e308):
        with pytest.raises(ValueError, match="--phi1"):
            phi1_deg(bad)


def test_bad_option_keeps_a_previous_build_untouched(place, capsys):
    out = Path(place.tmp / "previous")
    out.mkdir()
    (out / "report.json").write_text("{}")
    code = main(["build", str(SAMPLE), "--out", str(out), "--phi1", "400", "--quiet"])
    assert code == 2 and "--phi1" in capsys.readouterr().err
    assert sorted(p.name for p in out.iterdir()) == ["report.json"]


def test_analyze_at_the_full_turn_limit_is_accepted(place, capsys):
    out = place.tmp / "turn"
    assert main(["analyze", str(SAMPLE), "--out", str(out), "--phi1", "-360", "--quiet"]) == 0
    assert (out / "analysis.csv").is_file()
    assert capsys.readouterr().err == ""
