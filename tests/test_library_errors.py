"""The library's errors name Python arguments; the command line names its flags for the same.

One mistake per subsystem, made twice: through the Python API, where the exception is the
specific :class:`~rollerworm.geometry.errors.RollerwormError` subclass and its message starts
with the argument as a caller writes it (no ``--`` anywhere), and on the command line
(:func:`rollerworm.cli.main`), where the one line on stderr names the flag and the exit code is
2. Every error pickles with its attributes (it may cross a forked child or a dask worker).
"""

from __future__ import annotations

import pickle

import pytest
from conftest import SAMPLE

import rollerworm
from rollerworm.cli import main
from rollerworm.cli.flags import FLAGS, message, render
from rollerworm.exploration import executor
from rollerworm.exploration.executor import ClusterError, Executor, check_scheduler_address
from rollerworm.geometry.errors import ArgumentError, DesignError, RollerwormError
from rollerworm.geometry.numbers import Range, checked_argument, checked_number


@pytest.fixture(scope="module")
def design():
    return rollerworm.resolve(rollerworm.load_params(SAMPLE))


def _names_argument(exc: BaseException, argument: str) -> None:
    assert isinstance(exc, RollerwormError)
    assert str(exc).startswith(argument + " "), str(exc)
    assert "--" not in str(exc), str(exc)
    if isinstance(exc, ArgumentError):
        assert exc.argument == argument


def _cli_line(capsys, argv: list[str]) -> str:
    code = main(argv)
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert code == 2, captured.err
    assert len(lines) == 1 and lines[0].startswith("rollerworm: error: "), captured.err
    return lines[0].removeprefix("rollerworm: error: ")


# --- the hierarchy ----------------------------------------------------------------------------


def test_every_error_is_a_rollerworm_error_and_the_value_errors_stay_value_errors():
    assert issubclass(DesignError, RollerwormError) and issubclass(DesignError, ValueError)
    assert issubclass(ArgumentError, RollerwormError) and issubclass(ArgumentError, ValueError)
    assert issubclass(ClusterError, RollerwormError) and not issubclass(ClusterError, ValueError)


def test_errors_pickle_with_their_attributes():
    exc = ArgumentError('errors["centre_distance"]', 1e3, "is out of range [-1, 1]", "(mm)")
    back = pickle.loads(pickle.dumps(exc))
    assert type(back) is ArgumentError and str(back) == str(exc)
    assert (back.argument, back.value, back.reason, back.unit) == (
        exc.argument,
        exc.value,
        exc.reason,
        exc.unit,
    )
    shown = ArgumentError("split_shift", 1.0, "needs layout = split", "mm", "1")
    assert str(pickle.loads(pickle.dumps(shown))) == "split_shift 1 mm needs layout = split"
    refused = DesignError("roller_radius 12 mm collides", "roller_radius")
    design = pickle.loads(pickle.dumps(refused))
    assert design.parameter == "roller_radius" and str(design) == "roller_radius 12 mm collides"
    cluster = pickle.loads(pickle.dumps(ClusterError("tcp://h:1", "cannot be reached: x")))
    assert str(cluster) == "scheduler 'tcp://h:1' cannot be reached: x"
    assert (cluster.argument, cluster.value, cluster.reason) == (
        "scheduler",
        "tcp://h:1",
        "cannot be reached: x",
    )


def test_argument_error_message_is_argument_value_reason():
    exc = ArgumentError("steps", 0, "is out of range [1, 100000]")
    assert str(exc) == "steps 0 is out of range [1, 100000]"
    assert render(exc) == "--steps 0 is out of range [1, 100000]"
    with_unit = ArgumentError("torque_nm", -5, "is out of range (0, 1e+07]", "N m")
    assert str(with_unit) == "torque_nm -5 N m is out of range (0, 1e+07]"
    assert render(with_unit) == "--torque -5 N m is out of range (0, 1e+07]"


def test_one_number_check_raises_either_kind():
    allowed = Range(0.0, 1.0, lo_open=True, unit="mm", why="a reason")
    with pytest.raises(ArgumentError) as arg:
        checked_argument(2.0, "gap", allowed)
    with pytest.raises(DesignError) as des:
        checked_number(2.0, "--gap", 0.0, 1.0, lo_open=True, unit="mm", why="a reason")
    assert str(arg.value) == "gap 2.0 mm is out of range (0, 1] (a reason)"
    assert str(des.value) == "--gap 2.0 mm is out of range (0, 1] (a reason)"
    assert des.value.parameter == "--gap"
    assert checked_argument("0.5", "gap", allowed) == 0.5


def test_flags_table_maps_python_names_to_the_options_the_commands_take():
    assert FLAGS["steps"] == "--steps" and FLAGS["split_shift"] == "--split-shift"
    assert FLAGS["torque_nm"] == "--torque" and FLAGS["speed_rpm"] == "--speed"
    assert FLAGS["tool_diameter"] == "--tool-diameter" and FLAGS["scheduler"] == "--scheduler"
    assert (
        message(ArgumentError("ROLLERWORM_PROCESSES", "3", "must be 1 or 2"))
        == "ROLLERWORM_PROCESSES '3' must be 1 or 2"
    )  # no option sets it: shown as it is


# --- contact ----------------------------------------------------------------------------------


def test_tca_steps_names_steps(design, capsys):
    with pytest.raises(ArgumentError) as info:
        rollerworm.tca(design, steps=0)
    _names_argument(info.value, "steps")
    assert str(info.value) == "steps 0 is out of range [1, 100000]"
    line = _cli_line(capsys, ["tca", str(SAMPLE), "--steps", "0"])
    assert line == "--steps 0 is out of range [1, 100000]"


def test_tca_assembly_error_out_of_range_names_the_key(design, capsys):
    with pytest.raises(ArgumentError) as info:
        rollerworm.tca(design, errors={"centre_distance": 1e3}, steps=6)
    _names_argument(info.value, 'errors["centre_distance"]')
    assert "[-1, 1]" in str(info.value) and "mm" in str(info.value)
    line = _cli_line(capsys, ["tca", str(SAMPLE), "--error", "centre_distance=1e3"])
    assert line == "--error centre_distance=1e3 (mm) is out of range [-1, 1]"


def test_tca_unknown_assembly_error_names_errors(design, capsys):
    with pytest.raises(ArgumentError) as info:
        rollerworm.tca(design, errors={"centre_distanse": 0.01}, steps=6)
    _names_argument(info.value, "errors")
    assert "centre_distanse" in str(info.value) and "centre_distance" in str(info.value)
    line = _cli_line(capsys, ["tca", str(SAMPLE), "--error", "centre_distanse=0.01"])
    assert line.startswith(
        "--error: unknown assembly error 'centre_distanse'; known: centre_distance, "
    )


def test_tca_split_shift_on_a_single_worm_names_split_shift(design, capsys):
    with pytest.raises(ArgumentError) as info:
        rollerworm.tca(design, steps=6, split_shift=0.01)
    _names_argument(info.value, "split_shift")
    assert "needs layout = split" in str(info.value)
    line = _cli_line(capsys, ["tca", str(SAMPLE), "--split-shift", "0.01"])
    assert line == "--split-shift 0.01 mm needs layout = split (the design is single)"


def test_tca_wheel_axial_on_the_groove_floor_names_the_key(design, capsys):
    with pytest.raises(ArgumentError) as info:
        rollerworm.tca(design, errors={"wheel_axial": -0.9}, steps=6)
    _names_argument(info.value, 'errors["wheel_axial"]')
    line = _cli_line(capsys, ["tca", str(SAMPLE), "--error", "wheel_axial=-0.9"])
    assert line.startswith("--error wheel_axial=-0.9 mm puts the roller ends on the groove floor")


# --- load -------------------------------------------------------------------------------------


def test_load_torque_names_torque_nm(design, tmp_path, capsys):
    with pytest.raises(ArgumentError) as info:
        rollerworm.load_analysis(design, torque_nm=-5, speed_rpm=100)
    _names_argument(info.value, "torque_nm")
    assert str(info.value) == "torque_nm -5 N m is out of range (0, 1e+07]"
    line = _cli_line(
        capsys,
        ["load", str(SAMPLE), "--torque", "-5", "--speed", "100", "--out", str(tmp_path / "out")],
    )
    assert line == "--torque '-5' N m is out of range (0, 1e+07]"
    assert not (tmp_path / "out").exists()


def test_load_speed_and_steps_name_their_arguments(design):
    with pytest.raises(ArgumentError) as info:
        rollerworm.load_analysis(design, torque_nm=5, speed_rpm=float("nan"))
    _names_argument(info.value, "speed_rpm")
    with pytest.raises(ArgumentError) as info:
        rollerworm.load_analysis(design, torque_nm=5, speed_rpm=100, steps=1)
    _names_argument(info.value, "steps")
    assert str(info.value) == "steps 1 is out of range [2, 3600]"


def test_load_inputs_is_the_one_range_check_of_the_command_too():
    from rollerworm.load.analysis import LOAD_RANGES, load_inputs

    checked = load_inputs("5", "100", "fixed", "24", "40")
    assert (checked.torque_nm, checked.speed_rpm, checked.steps, checked.slices) == (
        5.0,
        100.0,
        24,
        40,
    )
    assert LOAD_RANGES["speed_rpm"].text() == "(0, 100000]"
    with pytest.raises(ArgumentError) as info:
        load_inputs("5", "100", "fixed", "24", "x")
    assert message(info.value) == "--slices 'x' is not a number"


# --- machining --------------------------------------------------------------------------------


def test_cutting_option_names_its_field(design, tmp_path, capsys):
    with pytest.raises(ArgumentError) as info:
        rollerworm.plan_machining(design, rollerworm.CuttingOptions(feed=0.0))
    _names_argument(info.value, "feed")
    assert str(info.value) == "feed 0.0 mm/min is out of range [1, 10000]"
    line = _cli_line(
        capsys, ["machine", str(SAMPLE), "--out", str(tmp_path / "out"), "--feed", "0"]
    )
    assert line == "--feed 0.0 mm/min is out of range [1, 10000]"
    assert not (tmp_path / "out").exists()


def test_roughing_tool_larger_than_the_roller_names_tool_diameter(design, capsys, tmp_path):
    with pytest.raises(ArgumentError) as info:
        rollerworm.plan_machining(design, rollerworm.CuttingOptions(tool_diameter=50.0))
    _names_argument(info.value, "tool_diameter")
    assert "at most the roller diameter 2R" in str(info.value)
    line = _cli_line(
        capsys, ["machine", str(SAMPLE), "--out", str(tmp_path / "out"), "--tool-diameter", "50"]
    )
    assert line.startswith("--tool-diameter 50.0 mm is out of range (0, ")


# --- geometry ---------------------------------------------------------------------------------


def test_bad_design_key_names_the_key(capsys):
    good = dict(centre_distance=75.0, roller_count=20, roller_radius=7.0)
    with pytest.raises(DesignError) as info:
        rollerworm.params_from_mapping({**good, "roller_radius": -7.0})
    _names_argument(info.value, "roller_radius")
    assert info.value.parameter == "roller_radius"
    line = _cli_line(capsys, ["info", str(SAMPLE), "--set", "roller_radius=-7"])
    assert line.startswith("roller_radius ") and "out of range" in line


# --- checker ----------------------------------------------------------------------------------


def test_check_steps_names_steps(capsys):
    params = rollerworm.load_params(SAMPLE)
    with pytest.raises(RollerwormError) as info:
        rollerworm.check(params, steps=0)
    _names_argument(info.value, "steps")
    line = _cli_line(capsys, ["check", str(SAMPLE), "--steps", "0"])
    assert line == "--steps 0 is out of range [1, 100000]"


# --- exploration ------------------------------------------------------------------------------


def test_malformed_scheduler_address_names_scheduler(tmp_path, capsys):
    with pytest.raises(ArgumentError) as info:
        check_scheduler_address("not an address")
    _names_argument(info.value, "scheduler")
    space = tmp_path / "space.toml"
    space.write_text("roller_radius = [5.0, 9.0]\n")
    line = _cli_line(
        capsys,
        [
            "explore",
            str(SAMPLE),
            "--space",
            str(space),
            "--trials",
            "2",
            "--out",
            str(tmp_path / "out"),
            "--scheduler",
            "not an address",
        ],
    )
    assert line == (
        "--scheduler 'not an address' is not a scheduler address such as tcp://127.0.0.1:8786"
    )


def test_unreachable_scheduler_is_a_cluster_error(monkeypatch, tmp_path, capsys):
    pytest.importorskip("distributed")
    monkeypatch.setattr(executor, "CONNECT_TIMEOUT_S", 0.5)
    address = "tcp://127.0.0.1:9"  # the discard port: nothing listens there
    with pytest.raises(ClusterError) as info:
        Executor(address)
    _names_argument(info.value, "scheduler")
    assert str(info.value).startswith(f"scheduler {address!r} cannot be reached")
    assert message(info.value).startswith(f"--scheduler {address!r} cannot be reached")
    space = tmp_path / "space.toml"
    space.write_text("roller_radius = [5.0, 9.0]\n")
    line = _cli_line(
        capsys,
        [
            "explore",
            str(SAMPLE),
            "--space",
            str(space),
            "--trials",
            "2",
            "--out",
            str(tmp_path / "out"),
            "--scheduler",
            address,
            "--quiet",
        ],
    )
    assert line.startswith(f"--scheduler {address!r} cannot be reached")


# --- contact's modules ------------------------------------------------------------------------


def test_contact_modules_import_only_earlier_ones_and_no_private_names():
    import ast
    from pathlib import Path

    import rollerworm.contact as contact

    order = ["errors", "placement", "gap", "rollers", "split", "tca", "sensitivity"]
    folder = Path(contact.__file__).parent
    assert sorted(order) == sorted(p.stem for p in folder.glob("*.py") if p.stem != "__init__")
    for module in order:
        for node in ast.walk(ast.parse((folder / f"{module}.py").read_text())):
            if isinstance(node, ast.ImportFrom) and node.level == 1:
                assert order.index(node.module) < order.index(module), (module, node.module)
            if isinstance(node, ast.ImportFrom):
                private = [a.name for a in node.names if a.name.startswith("_")]
                assert not private, (module, node.module, private)
