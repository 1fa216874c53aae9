"""Damaged and many-checkpoint logs: a corrupted chunk is dropped by its CRC, never decoded;
the checkpoint resume reads is the last one."""

from __future__ import annotations

from pathlib import Path

import pytest

from r2op.run.log import RunLogWriter
from r2op.run.log_reader import iter_messages, last_checkpoint, read_log

MARK = b"MARKER-MARKER-MARKER"


def _log(path: Path, subtasks: int) -> None:
    """Uncompressed small chunks (every subtask ends one), a checkpoint per subtask."""
    with RunLogWriter(path, operation="damage", seed=0, chunk_size=512, compression="none") as log:
        for k in range(subtasks):
            log.write_subtask(float(k), f"s{k}", k, "start", "running")
            log.write_log(float(k) + 0.5, f"s{k} {MARK.decode()} {k}")
            checkpoint = {"subtask": f"s{k}", "index": k, "q": [0.1 * k] * 3}
            log.write("/r2op/checkpoint", float(k) + 0.9, checkpoint)
            log.write_subtask(float(k) + 1.0, f"s{k}", k, "end", "ok")


def test_resume_reads_the_last_of_many_checkpoints(tmp_path: Path) -> None:
    path = tmp_path / "many.mcap"
    _log(path, 4)
    checkpoint = last_checkpoint(path)
    assert checkpoint is not None
    assert (checkpoint["index"], checkpoint["subtask"]) == (3, "s3")
    assert checkpoint["q"] == pytest.approx([0.3] * 3)


def test_a_corrupted_chunk_is_dropped_not_decoded(tmp_path: Path) -> None:
    """One byte of subtask s1's log text flipped inside its chunk: the chunk's CRC fails, so
    reading keeps the chunks before it and says why it stopped; nothing of the damaged
    chunk (the changed text) is ever returned."""
    path = tmp_path / "damaged.mcap"
    _log(path, 3)
    data = bytearray(path.read_bytes())
    where = data.index(MARK + b" 1")
    data[where] ^= 0x20  # "M" -> "m": still valid UTF-8 and JSON, only the CRC can tell
    path.write_bytes(bytes(data))
    log = read_log(path)
    texts = [m.data["message"] for m in iter_messages(path, ["/log"])]
    assert not any("mARKER" in t for t in texts)  # the damaged text is never decoded
    assert any(t.startswith("s0 ") for t in texts)  # the chunks before it are kept
    assert log.problem is not None and "crc" in log.problem.lower()


def test_resume_refuses_a_damaged_closed_log_unless_forced(tmp_path: Path) -> None:
    """A closed log with a damaged chunk in the middle would resume from an earlier
    checkpoint and repeat subtasks: resume says so (``--force`` resumes anyway); a killed
    writer's torn end is not damage."""
    from r2op.run.log_reader import damage

    path = tmp_path / "damaged.mcap"
    _log(path, 3)
    assert damage(path) is None
    data = bytearray(path.read_bytes())
    data[data.index(MARK + b" 1")] ^= 0x20
    path.write_bytes(bytes(data))
    assert damage(path) is not None
    torn = tmp_path / "torn.mcap"
    _log(torn, 3)
    torn.write_bytes(torn.read_bytes()[:-300])  # no footer: a killed writer
    assert damage(torn) is None


def test_resume_point_reads_what_the_three_readers_read(tmp_path: Path) -> None:
    """One reading gives the checkpoint, run metadata and damage that ``last_checkpoint``,
    ``read_log`` and ``damage`` give: of a closed log, a damaged one and a torn one."""
    from r2op.run.log_reader import damage, resume_point

    closed, damaged, torn = tmp_path / "closed.mcap", tmp_path / "damaged.mcap", tmp_path / "t.mcap"
    for path in (closed, damaged, torn):
        _log(path, 3)
    data = bytearray(damaged.read_bytes())
    data[data.index(MARK + b" 1")] ^= 0x20
    damaged.write_bytes(bytes(data))
    torn.write_bytes(torn.read_bytes()[:-300])
    for path in (closed, damaged, torn):
        point = resume_point(path)
        assert point.checkpoint == last_checkpoint(path)
        assert point.run == read_log(path).run and point.run
        assert point.damage == damage(path)
    assert resume_point(damaged).damage is not None
