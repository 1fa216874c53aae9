"""``r2op view`` refuses what it cannot show with a message and a usage exit code, never a
traceback; an operation with errors prints its diagnostics and exits 1, as ``compile``."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest
from cli_helpers import r2op_command

REPO = Path(__file__).resolve().parents[2]


def r2op(*args: str | Path, cwd: Path = REPO) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        r2op_command(*(str(a) for a in args)), capture_output=True, text=True, timeout=120, cwd=cwd
    )


def _files(tmp_path: Path) -> dict[str, Path]:
    junk = tmp_path / "junk.mcap"
    junk.write_text("not a log\n")
    torn = tmp_path / "torn.mcap"
    torn.write_bytes(b"\x89MCAP0\r\nnothing else")
    plan = tmp_path / "plan.json"
    plan.write_text('{"operation": "nobody", "subtasks": []}')
    broken = tmp_path / "broken.json"
    broken.write_text("{not json")
    return {"junk": junk, "torn": torn, "plan": plan, "broken": broken, "folder": tmp_path}


@pytest.mark.parametrize(
    ("name", "extra", "message"),
    [
        ("missing", (), "no such file: "),
        ("folder", (), "is a folder"),
        ("junk", (), "is not an r2op run log: it has no r2op.run metadata"),
        ("torn", (), "is not an r2op run log"),
        ("plan", (), "no operation called 'nobody' was found"),
        ("broken", (), "is not a plan file"),
        ("torn", ("--watch",), "--watch follows an operation file"),
        ("plan", ("--seed", "3"), "--seed plans an operation"),
    ],
)
def test_what_cannot_be_shown_is_a_usage_error(
    tmp_path: Path, name: str, extra: tuple[str, ...], message: str
) -> None:
    path = _files(tmp_path).get(name, tmp_path / "missing.mcap")
    done = r2op("view", path, "--no-browser", "--port", "0", *extra)
    assert done.returncode == 2, done.stderr
    assert message in done.stderr and "Traceback" not in done.stderr
    assert done.stdout == ""  # nothing was served


def test_an_operation_with_errors_prints_them_and_exits_1(tmp_path: Path) -> None:
    (tmp_path / "scenes").mkdir()
    scene = REPO / "operations" / "scenes" / "argos_mockup.yaml"
    (tmp_path / "scenes" / scene.name).write_text(scene.read_text())
    text = (REPO / "operations" / "first_reach.yaml").read_text()
    operation = tmp_path / "op.yaml"
    operation.write_text(text.replace("frame: r2/right_palm", "frame: r2/right_plam"))
    done = r2op("view", operation, "--no-browser", "--port", "0", cwd=tmp_path)
    assert done.returncode == 1, done.stderr
    assert "op.yaml:27:16: error[R101] unknown frame `r2/right_plam`" in done.stderr
    assert "Traceback" not in done.stderr and done.stdout == ""


def test_a_plan_file_is_served_and_a_sigterm_stops_it_with_exit_0(tmp_path: Path) -> None:
    """A plan file beside its operation is found by the operation's name and served; the
    first SIGTERM ends the view cleanly (exit 0, no traceback)."""
    import shutil
    import signal

    from r2op.view.screenshot import _URL

    shutil.copytree(REPO / "operations" / "scenes", tmp_path / "scenes")
    operation = tmp_path / "first_reach.yaml"
    shutil.copy(REPO / "operations" / "first_reach.yaml", operation)
    plan = tmp_path / "first.plan.json"
    assert r2op("plan", operation, "-o", plan, cwd=tmp_path).returncode == 0
    process = subprocess.Popen(
        r2op_command("view", str(plan), "--no-browser", "--port", "0"),
        cwd=tmp_path,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        assert process.stdout is not None
        url = None
        for line in process.stdout:  # the view prints its URL once it serves
            found = _URL.search(line)
            if found is not None:
                url = found.group(1)
                break
        assert url is not None and url.startswith("http://localhost:")
        process.send_signal(signal.SIGTERM)
        _, err = process.communicate(timeout=60)
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()
    assert process.returncode == 0, err
    assert "Traceback" not in err
    assert "the operation of" in err and "first_reach.yaml" in err
