"""Parameters: TOML loading, overrides, and one clear error per bad input (table-driven)."""

import dataclasses
import subprocess
import sys

import pytest
from conftest import SAMPLE

from rollerworm.geometry.errors import DesignError
from rollerworm.geometry.params import DriveParams, load_params, parse_override
from rollerworm.geometry.rules import resolve


def test_sample_loads_with_the_papers_values(sample_params):
    p = sample_params
    assert (p.centre_distance, p.worm_starts, p.roller_count, p.roller_radius) == (75, 1, 20, 7)
    assert p.throat_coefficient == 0.16 and p.layout == "single"


def test_rules_give_documented_dimensions(sample_design):
    d = sample_design
    assert d.reference_radius == pytest.approx(0.16 * 75)
    assert d.tip_radius == pytest.approx(12 + 3.5) and d.root_radius == pytest.approx(12 - 3.5)
    assert (d.u_min, d.u_max) == pytest.approx((8.5 + 1.05, 15.5 + 1.05))


def test_overrides_replace_rules():
    d = resolve(load_params(SAMPLE, ["worm_tip_radius=16", "worm_length=70", "hand=left"]))
    assert d.tip_radius == 16 and d.worm_length == 70 and d.hand == -1


def test_override_values_are_read_as_toml():
    assert parse_override("roller_count=20") == ("roller_count", 20)
    assert parse_override("roller_radius = 7.5") == ("roller_radius", 7.5)
    assert parse_override('hand="left"') == ("hand", "left")
    assert parse_override("hand=left") == ("hand", "left")


BAD = [
    # (overrides, parameter named in the error, words in the message)
    (["bogus_key=1"], "bogus_key", "unknown parameter"),
    (["centre_distance=-75"], "centre_distance", "out of range"),
    (["centre_distance=nan"], "centre_distance", "finite"),
    (["roller_radius=inf"], "roller_radius", "finite"),
    (["roller_radius=0"], "roller_radius", "out of range"),
    (["roller_count=20.5"], "roller_count", "integer"),
    (["roller_count=2"], "roller_count", "out of range"),
    (['roller_count="twenty"'], "roller_count", "number"),
    (["worm_starts=true"], "worm_starts", "number"),
    (["worm_starts=10", "roller_count=10"], "worm_starts", "smaller than roller_count"),
    (["hand=sideways"], "hand", "not one of"),
    (["layout=double"], "layout", "not one of"),
    (["throat_coefficient=1.5"], "throat_coefficient", "out of range"),
    (["roller_radius=12"], "roller_radius", "collide"),
    (["roller_count=40"], "roller_radius", "collide"),
    (["roller_count=32", "min_roller_gap=0"], "roller_radius", "thread"),
    (["roller_radius=40"], "roller_radius", "half the centre distance"),
    (["worm_tip_radius=11"], "worm_tip_radius", "root"),
    (["worm_root_radius=13"], "worm_root_radius", "root"),
    (["worm_tip_radius=70"], "worm_tip_radius", "roller circle"),
    (["roller_u_min=8"], "roller_u_min", "inside the worm root"),
    (["roller_u_max=15"], "roller_u_max", "inside the worm tip"),
    (["worm_root_radius=5", "roller_u_min=5.5", "worm_length=90"], "worm_length", "undercut"),
    (["worm_root_radius=3", "roller_u_min=3.2"], "roller_u_min", "undercut"),
    (["worm_bore_diameter=16"], "worm_bore_diameter", "wall"),
    (["wheel_bore_diameter=130"], "wheel_bore_diameter", "roller circle"),
    (["pin_diameter=15"], "pin_diameter", "roller diameter"),
    (["worm_chamfer=-1"], "worm_chamfer", "out of range"),
    (["layout=split", "split_gap=60"], "split_gap", "one axial pitch"),
]


@pytest.mark.parametrize("overrides, name, words", BAD, ids=[" ".join(b[0]) for b in BAD])
def test_bad_input_raises_design_error_naming_the_parameter(overrides, name, words):
    with pytest.raises(DesignError) as err:
        resolve(load_params(SAMPLE, overrides))
    assert err.value.parameter == name
    assert name in str(err.value) and words in str(err.value)


def test_missing_required_key_is_named(tmp_path):
    cfg = tmp_path / "d.toml"
    cfg.write_text("centre_distance = 75\nroller_count = 20\n")
    with pytest.raises(DesignError, match="roller_radius must be set"):
        load_params(cfg)


@pytest.mark.parametrize(
    "text, words",
    [("centre_distance = = 1\n", "not valid TOML"), ("[drive]\ncentre_distance = 75\n", "tables")],
)
def test_malformed_file_is_one_clear_error(tmp_path, text, words):
    cfg = tmp_path / "d.toml"
    cfg.write_text(text)
    with pytest.raises(DesignError, match=words):
        load_params(cfg)


def test_params_are_frozen(sample_params):
    with pytest.raises(dataclasses.FrozenInstanceError):
        sample_params.roller_radius = 8  # type: ignore[misc]
    assert "roller_radius" in DriveParams.keys()


@pytest.mark.parametrize(
    "args, words",
    [
        (["--set", "roller_count=20.5"], "roller_count"),
        (["--set", "roller_radius=12"], "roller_radius"),
        (["--set", "nonsense"], "key=value"),
        (["--bogus"], "unrecognized"),
    ],
)
def test_cli_info_exits_2_with_one_line_and_no_traceback(args, words):
    res = subprocess.run(
        [sys.executable, "-m", "rollerworm.cli", "info", str(SAMPLE), *args],
        capture_output=True,
        text=True,
    )
    assert res.returncode == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and words in lines[0] and "Traceback" not in res.stderr


def test_cli_missing_config_file_exits_2():
    res = subprocess.run(
        [sys.executable, "-m", "rollerworm.cli", "info", "/no/such.toml"],
        capture_output=True,
        text=True,
    )
    assert res.returncode == 2 and "does not exist" in res.stderr


def test_cli_info_json_has_the_stable_keys():
    import json

    res = subprocess.run(
        [sys.executable, "-m", "rollerworm.cli", "info", str(SAMPLE), "--json", "--quiet"],
        capture_output=True,
        text=True,
        check=True,
    )
    info = json.loads(res.stdout)
    for key in (
        "centre_distance_mm",
        "roller_radius_mm",
        "worm_starts",
        "roller_count",
        "roller_working_length_mm",
        "worm_tip_radius_mm",
        "worm_root_radius_mm",
        "worm_length_mm",
        "wheel_working_angle_deg",
        "rollers_in_mesh",
        "undercut_margin_mm",
        "layout",
    ):
        assert key in info
    assert info["roller_working_length_mm"] == pytest.approx([9.55, 16.55])
    assert info["rollers_in_mesh"] == {"min": 4, "max": 5}
