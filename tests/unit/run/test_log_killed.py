"""A run log survives its writer being killed (SIGKILL) mid-way."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from mcap.reader import NonSeekingReader

from r2op.run.log_reader import read_log

REPO = Path(__file__).resolve().parents[3]

WRITER = textwrap.dedent(
    """
    import sys, time
    from r2op.run.log import RunLogWriter

    names = [f"joint{k}" for k in range(29)]
    with RunLogWriter(sys.argv[1], operation="endless", seed=0, chunk_size=4096) as log:
        written, t = 0, 0.0
        for subtask in range(1_000_000):
            log.write_subtask(t, f"s{subtask}", subtask, "start", "running")
            for k in range(40):
                t += 0.02
                log.write_joint_states(t, names, [written * 1e-3] * 29)
                log.write_log(t, f"message {written}")
                written += 2
            log.write_subtask(t, f"s{subtask}", subtask, "end", "ok")  # flushes
            written += 2
            print(written, flush=True)  # everything so far is in the file
            time.sleep(0.005)
    """
)


@pytest.mark.skipif(not hasattr(signal, "SIGKILL"), reason="needs POSIX signals")
def test_killed_writer_leaves_its_flushed_messages_readable(tmp_path: Path) -> None:
    path = tmp_path / "killed.mcap"
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    child = subprocess.Popen(
        [sys.executable, "-c", WRITER, str(path)], stdout=subprocess.PIPE, text=True, env=env
    )
    assert child.stdout is not None
    flushed = 0
    try:
        for line in child.stdout:
            flushed = int(line)
            if flushed >= 5 * 82:
                break
        os.kill(child.pid, signal.SIGKILL)
    finally:
        child.wait(timeout=30)
    assert child.returncode == -signal.SIGKILL
    assert flushed >= 5 * 82

    log = read_log(path)
    assert not log.complete and log.problem is not None
    assert log.run["operation"] == "endless"
    recovered = log.message_count
    assert recovered >= flushed  # nothing flushed is lost
    assert recovered < flushed + 2 * 82 + 4096  # at most the open chunk after that
    ended = [s for s in log.subtasks if s.status == "ok"]
    assert len(ended) >= 5 and [s.index for s in ended] == list(range(len(ended)))
    assert log.stop is None  # the writer never got to say why it stopped

    # mcap's own linear reader agrees, up to the torn record where it raises
    count = 0
    with path.open("rb") as stream, pytest.raises(Exception):  # noqa: B017 - EndOfFile, zstd…
        for _ in NonSeekingReader(stream).iter_messages(log_time_order=False):
            count += 1
    assert count == recovered
