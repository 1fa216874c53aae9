"""``--watch``: saves are noticed, and only what an edit changed is planned again."""

from __future__ import annotations

import shutil
import threading
from pathlib import Path

from conftest import REPO

from r2op.view.session import OperationSession
from r2op.view.watch import watch


def _copy(tmp_path: Path) -> Path:
    shutil.copytree(REPO / "operations" / "scenes", tmp_path / "scenes")
    target = tmp_path / "first_reach.yaml"
    shutil.copy(REPO / "operations" / "first_reach.yaml", target)
    return target


def test_an_edit_re_plans_the_subtasks_it_changes(tmp_path: Path) -> None:
    path = _copy(tmp_path)
    session = OperationSession(path)
    first = session.update()
    assert first.compiled and first.planned == ("reach", "back-to-stow") and first.reused == ()
    assert first.files == (path, tmp_path / "scenes" / "argos_mockup.yaml")
    again = session.update()  # saved unchanged: nothing is planned
    assert again.planned == () and again.reused == ("reach", "back-to-stow")
    # The last subtask's planner budget: only it is planned again.
    text = path.read_text()
    path.write_text(text + "    planner: {time_limit: 4.0}\n")
    last = session.update()
    assert last.planned == ("back-to-stow",) and last.reused == ("reach",)
    # The reach's goal: it ends elsewhere, so the subtask after it is planned again too.
    path.write_text(text.replace("[0.40, 0.38, -0.25]", "[0.40, 0.36, -0.25]"))
    moved = session.update()
    assert moved.planned == ("reach", "back-to-stow") and moved.scene is not None


def test_an_edit_with_errors_keeps_the_scene_and_shows_them(tmp_path: Path) -> None:
    path = _copy(tmp_path)
    session = OperationSession(path)
    good = session.update()
    path.write_text(path.read_text().replace("frame: r2/right_palm", "frame: r2/right_plam"))
    bad = session.update()
    assert not bad.compiled and bad.scene is not None and good.scene is not None
    assert bad.scene.timeline is good.scene.timeline  # the last good drawing stays
    (note,) = [n for n in bad.scene.notes if n.code == "R101"]
    assert "r2/right_plam" in note.text and note.frames == ("r2/right_palm",)  # did you mean


def test_a_save_is_reported_once_it_is_whole(tmp_path: Path) -> None:
    path = tmp_path / "op.yaml"
    path.write_text("a")
    stop, seen = threading.Event(), threading.Event()
    calls: list[str] = []

    def changed() -> None:
        calls.append(path.read_text())
        seen.set()

    thread = threading.Thread(target=watch, args=(lambda: [path], changed, stop, 0.02))
    thread.start()
    try:
        for size in range(2, 50):  # a save before the watcher's first look goes unseen
            path.write_text("b" * size)  # another size: within a clock tick, mtime may stay
            if seen.wait(0.5):
                break
    finally:
        stop.set()
        thread.join()
    assert calls == ["b" * size]  # once, and the file as saved
