"""Output files: checked before any work, written whole or not at all, never lost."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from r2op.outputs import OutputError, check_output, write_atomically, write_or_keep


def test_a_new_file_in_an_existing_folder_and_the_null_device_are_writable(
    tmp_path: Path,
) -> None:
    check_output(tmp_path / "new.json")
    (tmp_path / "old.json").write_text("old")
    check_output(tmp_path / "old.json")
    check_output(Path(os.devnull))


@pytest.mark.parametrize(
    ("make", "reason"),
    [
        (lambda d: d / "missing" / "p.json", "folder"),
        (lambda d: d, "it is a folder"),
        (lambda d: _fifo(d / "pipe"), "special file"),
        (lambda d: _broken_link(d / "link"), "broken symbolic link"),
        (lambda d: _file(d / "f") / "p.json", "is not a folder"),
    ],
)
def test_unwritable_paths_are_refused_with_the_reason(
    tmp_path: Path, make: object, reason: str
) -> None:
    path = make(tmp_path)  # type: ignore[operator]
    with pytest.raises(OutputError, match=reason):
        check_output(path)


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="no /dev/full")
def test_a_device_is_refused() -> None:
    with pytest.raises(OutputError, match="special file"):
        check_output(Path("/dev/full"))


@pytest.mark.skipif(os.geteuid() == 0, reason="root may write anywhere")
def test_a_read_only_folder_is_refused(tmp_path: Path) -> None:
    folder = tmp_path / "ro"
    folder.mkdir()
    folder.chmod(0o555)
    try:
        with pytest.raises(OutputError, match="not writable"):
            check_output(folder / "p.json")
    finally:
        folder.chmod(0o755)


def test_an_atomic_write_replaces_the_file_and_leaves_nothing_beside_it(tmp_path: Path) -> None:
    target = tmp_path / "plan.json"
    target.write_text("old")
    write_atomically(target, "new ✓")
    assert target.read_text(encoding="utf-8") == "new ✓"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plan.json"]


def test_a_failed_write_keeps_the_old_file_and_the_new_text(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    target = tmp_path / "plan.json"
    target.write_text("old")

    def disk_full(source: str, destination: str) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", disk_full)
    with pytest.raises(OutputError, match="No space left on device; the output is kept in") as e:
        write_or_keep(target, "the finished plan")
    assert target.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plan.json"]  # no temporary left
    kept = Path(str(e.value).rsplit(" kept in ", 1)[1])
    assert kept.read_text() == "the finished plan"
    kept.unlink()


def _fifo(path: Path) -> Path:
    os.mkfifo(path)
    return path


def _broken_link(path: Path) -> Path:
    path.symlink_to(path.parent / "nowhere")
    return path


def _file(path: Path) -> Path:
    path.write_text("x")
    return path


def test_an_atomic_write_keeps_permissions_and_follows_a_link(tmp_path: Path) -> None:
    private = tmp_path / "private.json"
    private.write_text("old")
    private.chmod(0o600)
    write_atomically(private, "new")
    assert private.read_text() == "new" and (private.stat().st_mode & 0o777) == 0o600
    link = tmp_path / "latest.json"
    link.symlink_to(private)
    write_atomically(link, "newer")
    assert link.is_symlink() and private.read_text() == "newer"


def test_the_standard_streams_are_outputs_and_odd_names_are_refused_not_raised(
    tmp_path: Path,
) -> None:
    check_output(Path("/dev/stdout"))
    with pytest.raises(OutputError, match="cannot write"):
        check_output(tmp_path / ("x" * 300) / "p.json")  # a name too long: ENAMETOOLONG
