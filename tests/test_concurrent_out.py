"""One writer per output folder: a command holds ``DIR/.rollerworm.lock`` while it writes.

Two real ``rollerworm build`` processes into one ``--out``: the second is refused at once
(exit 2, one line naming ``--out`` and the first's pid) and the first's files are one complete
build. Every other command that writes a folder is refused the same way, touching nothing; a
lock file left by a dead process blocks no one.
"""

from __future__ import annotations

import fcntl
import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from rollerworm.cli import main
from rollerworm.export.folder import LOCK_NAME, FolderInUseError, ensure_writable_dir, locked_dir
from rollerworm.pipelines.build import DEFAULT_FORMATS, build_files

SAMPLE = Path(__file__).resolve().parent.parent / "samples" / "paper-a75-z20.toml"
SPACE = SAMPLE.with_name("explore-a75-z20.toml")
TOLERANCES = SAMPLE.with_name("tolerances-a75-z20.toml")

# a process that takes the lock of argv[1] as "rollerworm build", says so, and waits
HOLDER = textwrap.dedent(
    """
    import sys, time
    from rollerworm.export.folder import locked_dir
    with locked_dir(sys.argv[1], "rollerworm build"):
        print("held", flush=True)
        time.sleep(600)
    """
)


def _cli(*argv: str, **kwargs) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, "-m", "rollerworm.cli", *argv],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        **kwargs,
    )


def _lock_content(folder: Path) -> dict | None:
    try:
        return json.loads((folder / LOCK_NAME).read_text())
    except (OSError, ValueError):
        return None


def _is_held(folder: Path) -> bool:
    """A non-blocking flock attempt on the folder's lock file: held by someone else."""
    fd = os.open(folder / LOCK_NAME, os.O_RDONLY)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        return True
    finally:
        os.close(fd)
    return False


def _wait_until_held_by(folder: Path, proc: subprocess.Popen, timeout: float = 60.0) -> None:
    """Wait until ``proc`` holds ``folder``'s lock: its lock file names ``proc``'s pid (written
    once it is held, so the probe never takes a lock ``proc`` is about to take)."""
    deadline = time.monotonic() + timeout
    while (_lock_content(folder) or {}).get("pid") != proc.pid:
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline, "the lock was never taken"
        time.sleep(0.02)
    assert _is_held(folder)


def _snapshot(folder: Path) -> dict[str, tuple[int, int, int, bytes]]:
    """Every file of ``folder``: inode, size, mtime and contents."""
    return {
        p.name: (p.stat().st_ino, p.stat().st_size, p.stat().st_mtime_ns, p.read_bytes())
        for p in folder.iterdir()
    }


def _refusal(folder: Path, pid: int, command: str = "rollerworm build") -> str:
    return (
        f"rollerworm: error: --out {str(folder)!r} is in use by {command} (pid {pid}); "
        "wait for it or choose another folder"
    )


@pytest.fixture
def held(tmp_path):
    """``tmp_path/out`` locked by another process as ``rollerworm build``, holding a file of a
    previous run; yields ``(folder, holder process)``."""
    folder = tmp_path / "out"
    folder.mkdir()
    (folder / "report.json").write_text("{}")
    proc = subprocess.Popen(
        [sys.executable, "-c", HOLDER, str(folder)], stdout=subprocess.PIPE, text=True
    )
    try:
        assert proc.stdout.readline().strip() == "held"
        yield folder, proc
    finally:
        proc.kill()
        proc.wait()


@pytest.mark.proof  # 5-18 s: the default set keeps under 5 min
def test_second_build_into_the_same_folder_is_refused_and_the_first_completes(tmp_path):
    out = tmp_path / "out"
    args = ("build", str(SAMPLE), "--out", str(out), "--quiet")
    first = _cli(*args)
    try:
        _wait_until_held_by(out, first)
        lock_before = (out / LOCK_NAME).stat().st_ino, (out / LOCK_NAME).read_bytes()
        second = _cli(*args)
        _, err = second.communicate(timeout=120)
        assert second.returncode == 2, err
        assert err.splitlines() == [_refusal(out, first.pid)]
        if first.poll() is None:  # still building: the second left its lock file as it was
            assert ((out / LOCK_NAME).stat().st_ino, (out / LOCK_NAME).read_bytes()) == (
                lock_before
            )
        _, first_err = first.communicate(timeout=300)
    finally:
        first.kill()
        first.wait()
    assert first.returncode == 0, first_err
    report = json.loads((out / "report.json").read_text())
    expected = build_files(DEFAULT_FORMATS)
    assert report["files"] == expected
    on_disk = {p.name: p.stat() for p in out.iterdir()}
    assert sorted(on_disk) == sorted(expected)  # no lock file, no temporary file, nothing else
    assert all(st.st_size > 0 for st in on_disk.values())
    newest = max(st.st_mtime_ns for st in on_disk.values())
    assert on_disk["report.json"].st_mtime_ns == newest  # written last: it vouches for the rest


@pytest.mark.parametrize(
    "argv",
    [
        ["build", "{sample}", "--out", "{out}"],
        ["tca", "{sample}", "--out", "{out}", "--steps", "4"],
        ["load", "{sample}", "--torque", "50", "--speed", "1000", "--out", "{out}"],
        ["machine", "{sample}", "--out", "{out}"],
        ["analyze", "{sample}", "--out", "{out}"],
        ["sweep", "{sample}", "--param", "roller_radius", "--values", "6,7", "--out", "{out}"],
        ["explore", "{sample}", "--space", "{space}", "--trials", "2", "--out", "{out}"],
        [
            "tolerance",
            "{sample}",
            "--tolerances",
            "{tolerances}",
            "--samples",
            "2",
            "--out",
            "{out}",
        ],  # fmt: skip
    ],
    ids=lambda argv: argv[0],
)
def test_every_command_writing_a_folder_is_refused_while_it_is_held(held, capsys, argv):
    folder, holder = held
    before = _snapshot(folder)
    filled = [a.format(sample=SAMPLE, out=folder, space=SPACE, tolerances=TOLERANCES) for a in argv]
    assert main([*filled, "--quiet"]) == 2
    captured = capsys.readouterr()
    assert captured.err.splitlines() == [_refusal(folder, holder.pid)]
    assert captured.out == ""
    assert _snapshot(folder) == before  # nothing in the folder touched, the lock file neither


def test_library_writer_refuses_a_held_folder_and_names_it_out(held):
    folder, holder = held
    with pytest.raises(FolderInUseError, match=r"^out '.*' is in use by rollerworm build") as e:
        ensure_writable_dir(folder)
    assert e.value.holder.pid == holder.pid and e.value.argument == "out"
    with pytest.raises(FolderInUseError):
        with locked_dir(folder):
            pass


def test_a_lock_left_by_a_killed_process_blocks_no_one(tmp_path):
    folder = tmp_path / "out"
    proc = subprocess.Popen(
        [sys.executable, "-c", HOLDER, str(folder)], stdout=subprocess.PIPE, text=True
    )
    assert proc.stdout.readline().strip() == "held"
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    # the file stays, naming the dead process; the kernel dropped its flock
    assert _lock_content(folder) == {"pid": proc.pid, "command": "rollerworm build"}
    assert not _is_held(folder)
    with locked_dir(folder, "rollerworm test") as f:
        assert _lock_content(f) == {"pid": os.getpid(), "command": "rollerworm test"}
        ensure_writable_dir(f)  # this process holds it: passes
    assert list(folder.iterdir()) == []  # released: the lock file is gone, the folder kept


def test_a_stale_lock_file_does_not_block_a_command(tmp_path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    (out / LOCK_NAME).write_text('{"pid": 999999, "command": "rollerworm build"}\n')
    # a design the rules refuse once the folder is locked: fast, and past the lock
    code = main(["tca", str(SAMPLE), "--out", str(out), "--set", "roller_radius=12", "--quiet"])
    err = capsys.readouterr().err.splitlines()
    assert code == 2 and len(err) == 1 and "roller_radius" in err[0] and "in use" not in err[0]
    assert list(out.iterdir()) == []  # taken over, then released: the stale file is gone


def test_nested_locks_of_one_process_pass_and_the_outer_one_releases(tmp_path):
    folder = tmp_path / "a" / "b"
    with locked_dir(folder) as f:
        with locked_dir(folder):
            assert _is_held(f)
        assert _is_held(f)  # the inner block left it held
    assert not (tmp_path / "a").exists()  # created for the lock, left empty: removed again


def test_refused_design_leaves_no_folder_behind(tmp_path, capsys):
    out = tmp_path / "new" / "out"
    code = main(["tca", str(SAMPLE), "--out", str(out), "--set", "roller_radius=12", "--quiet"])
    assert code == 2 and "roller_radius" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []
