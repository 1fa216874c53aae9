"""The view's parts on small inputs: chaining transforms, cones of orientation tolerances,
diagnostics linked to frames, merged meshes, and the kind of an input file."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from r2op.diagnostics import Diagnostic, Severity, Span
from r2op.view.inputs import InputError, input_kind, operation_of_plan
from r2op.view.meshes import cone, merged
from r2op.view.model import Geometry, SubtaskSpan, Timeline
from r2op.view.notes import note_of
from r2op.view.poses import timeline_of_transforms
from r2op.view.volumes import entry_volumes, subtask_volumes


def _tf(parent: str, child: str, x: float, yaw: float = 0.0) -> dict[str, object]:
    s, c = math.sin(yaw / 2), math.cos(yaw / 2)
    return {
        "parent_frame_id": parent,
        "child_frame_id": child,
        "translation": {"x": x, "y": 0.0, "z": 0.0},
        "rotation": {"x": 0.0, "y": 0.0, "z": s, "w": c},
    }


def test_transforms_are_chained_to_the_world_and_parents_may_change() -> None:
    first = [_tf("world", "base", 1.0, math.pi / 2), _tf("world", "box", 5.0)]
    held = [_tf("world", "base", 2.0, math.pi / 2), _tf("hand", "box", 0.5)]
    static = [_tf("base", "hand", 1.0)]
    offsets = {"box/handle": ("box", np.diag([1.0, 1.0, 1.0, 1.0]))}
    timeline = timeline_of_transforms([0.0, 1.0], [first, held], static, offsets)
    hand = timeline.pose("hand", 0)
    assert hand is not None and np.allclose(hand[:3, 3], [1.0, 1.0, 0.0])  # turned 90°
    box0, box1 = timeline.pose("box", 0), timeline.pose("box/handle", 1)
    assert box0 is not None and np.allclose(box0[:3, 3], [5.0, 0.0, 0.0])
    assert box1 is not None and np.allclose(box1[:3, 3], [2.0, 1.5, 0.0])  # in the hand
    assert timeline.sample(0.5) == 0 and timeline.sample(7.0) == 1 and timeline.sample(-1) == 0


def _one_frame_timeline() -> Timeline:
    poses = np.tile(np.eye(4), (1, 2, 1, 1))
    poses[0, 1, :3, 3] = (0.0, 0.0, 1.0)
    return Timeline(np.zeros(1), ("foot", "waist"), poses)


def test_an_orientation_tolerance_is_a_cone_per_held_axis() -> None:
    entry = {
        "origin": "path",
        "name": "argos",
        "frame": "waist",
        "relative_to": "foot",
        "target": "captured at subtask start",
        "orientation": [0.005, 0.005, "inf"],
        "position": {"box": [0.1, 0.2, 0.3]},
    }
    volumes, why = entry_volumes(0, entry, _one_frame_timeline(), 0, None)
    assert why is None
    box, tilt = volumes  # x and y are not held: a free yaw turns them
    assert box.shape == "box" and box.size == (0.1, 0.2, 0.3)
    assert np.allclose(box.pose[:3, 3], [0.0, 0.0, 1.0])  # captured: the waist in the foot
    assert tilt.shape == "cone" and tilt.size[0] == pytest.approx(0.005)
    assert np.allclose(tilt.pose[:3, 2], [0.0, 0.0, 1.0])
    entry["orientation"] = [0.1, 0.2, 0.3]
    entry.pop("position")
    cones, _ = entry_volumes(0, entry, _one_frame_timeline(), 0, None)
    assert [c.size[0] for c in cones] == [0.3, 0.3, 0.2]
    assert np.allclose(cones[0].pose[:3, 2], [1.0, 0.0, 0.0])  # the x axis's cone along x


def test_a_volume_relative_to_an_unknown_frame_is_listed_as_not_drawn() -> None:
    compiled = {
        "subtasks": [
            {
                "index": 0,
                "name": "reach",
                "acm": [],
                "path_stack": [],
                "goal_stack": [
                    {
                        "origin": "goal",
                        "name": None,
                        "frame": "waist",
                        "relative_to": "rack/front",
                        "target": {"xyz": [0, 0, 0]},
                        "position": {"sphere": 0.1},
                    }
                ],
            }
        ]
    }
    span = SubtaskSpan(0, "reach", "motion", "ok", 0.0, 1.0, "foot")
    volumes, missing = subtask_volumes(compiled, [span], _one_frame_timeline(), None)
    assert volumes == [] and missing == [
        "reach: goal waist in rack/front: the frame rack/front is not known here"
    ]


def test_a_diagnostic_is_linked_to_the_frames_it_names() -> None:
    diagnostic = Diagnostic(
        "R101",
        Severity.ERROR,
        "unknown frame `r2/right_plam`",
        Span.point("op.yaml", 27, 16),
        "did you mean `r2/right_palm`?",
    )
    note = note_of(diagnostic, {"r2/right_palm", "r2/left_palm"})
    assert note.text == "op.yaml:27:16: unknown frame `r2/right_plam`"
    assert note.frames == ("r2/right_palm",) and note.severity == "error"
    pair = Diagnostic("P201", Severity.ERROR, "collided (r2/backpack–r2/right_palm ×12)")
    assert note_of(pair, {"r2/backpack", "r2/right_palm"}).frames == (
        "r2/backpack",
        "r2/right_palm",
    )


def test_meshes_merge_placed_primitives_and_cones_open_along_z() -> None:
    shifted = np.eye(4)
    shifted[:3, 3] = (1.0, 0.0, 0.0)
    box = Geometry("box", (0.2, 0.2, 0.2), np.eye(4), (1, 1, 1, 1))
    ball = Geometry("sphere", (0.1,), shifted, (1, 1, 1, 1))
    vertices, triangles = merged([box, ball])
    assert triangles.max() == len(vertices) - 1
    assert vertices[:8].max() == pytest.approx(0.1) and vertices[8:, 0].min() == pytest.approx(0.9)
    tip, faces = cone(math.radians(45), 0.1)
    assert np.allclose(tip[0], 0) and np.allclose(tip[1:-1, 2], 0.1)
    assert np.allclose(np.hypot(tip[1:-1, 0], tip[1:-1, 1]), 0.1)
    assert faces.max() == len(tip) - 1


def test_inputs_are_told_apart_and_a_plan_finds_its_operation(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    (tmp_path / "log.bin").write_bytes(b"\x89MCAP0\r\n....")
    (tmp_path / "plan.out").write_text('  {"operation": "x"}')
    (tmp_path / "op.yaml").write_text("version: 1\nname: reach-out  # the tutorial's\n")
    assert input_kind(tmp_path / "log.bin") == "log"
    assert input_kind(tmp_path / "plan.out") == "plan"
    assert input_kind(tmp_path / "op.yaml") == "operation"
    monkeypatch.chdir(tmp_path)
    assert operation_of_plan(tmp_path / "plan.out", "reach-out") == (tmp_path / "op.yaml").resolve()
    with pytest.raises(InputError, match="no operation called 'other'"):
        operation_of_plan(tmp_path / "plan.out", "other")
