"""The viser view of a scene, driven as the panel drives it (no browser)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from r2op.view.log import log_scene
from r2op.view.server import View


def test_scrubbing_moves_the_frames_and_follows_the_subtasks(first_reach_log: Path) -> None:
    scene = log_scene(first_reach_log)
    view = View(0)
    try:
        view.show(scene)
        assert view.port > 0
        body = next(b for b in scene.bodies if b.name == "r2/right_palm")
        node = view._nodes[body.frame]
        start = node.position.copy()
        reach, back = scene.subtasks
        late = reach.end - 0.05  # near the end of the reach
        view._time.value = late  # as the slider does
        view._set_time(late)
        moved = scene.timeline.pose(body.frame, scene.timeline.sample(late))
        assert moved is not None and np.allclose(node.position, moved[:3, 3])
        assert not np.allclose(node.position, start)
        assert "**reach**" in view._now.content and "ARGOS tilt" in view._now.content
        shown = [h.visible for h in view._volumes[0]]
        assert shown and all(shown) and not any(h.visible for h in view._volumes[1])
        view._set_time(back.start + 0.1)
        assert "**back-to-stow**" in view._now.content
        assert all(h.visible for h in view._volumes[1])
        assert "ACM changes in force" in view._details.content
        view.select("r2/right_palm")
        text = view._frame_text.content
        assert "in world: xyz" in text and "(robot root)" in text and "(subtask root)" in text
        view.show(scene, frame_camera=False)  # a re-plan draws anew
        assert view._selected == "r2/right_palm"
    finally:
        view.stop()


def test_hidden_robot_draws_no_robot_body(first_reach_log: Path) -> None:
    scene = log_scene(first_reach_log)
    view = View(0, hide={"robot"})
    try:
        view.show(scene)
        assert len(view._bodies) == sum(b.kind == "object" for b in scene.bodies)
    finally:
        view.stop()
