"""The scene graph ``r2op view`` draws, built for each kind of input: an operation (with its
plan), a plan file and a run log of the tutorial's operation."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from conftest import Planned

from r2op.plan.operation import plan_json
from r2op.robot.kinematics import Kinematics
from r2op.view.log import LogInputError, log_scene
from r2op.view.model import ViewScene
from r2op.view.operation import PlanFileError, operation_scene, planned_of, planned_of_file

RIGHT_PALM, WAIST, LEFT_FOOT = "r2/right_palm", "r2/waist_center", "r2/left_leg/gripper/tip"


def _common(scene: ViewScene, planned: Planned) -> None:
    """What every input's scene has: the robot's collision model on its links, the
    scene's objects, subtasks on a timeline, and the first subtask's volumes."""
    robot = planned.robot
    links = {b.name for b in scene.bodies if b.kind == "robot"}
    assert links == set(robot.description.collision)
    objects = {b.name for b in scene.bodies if b.kind == "object"}
    assert {"handrail_3", "rack", "ctb"} <= objects
    assert [s.name for s in scene.subtasks] == ["reach", "back-to-stow"]
    times = scene.timeline.times
    assert np.all(np.diff(times) >= 0) and scene.timeline.poses.shape[0] == len(times)
    reach, back = scene.subtasks
    assert reach.start <= reach.end <= back.start < back.end <= scene.timeline.end + 1e-9
    assert reach.root == WAIST and back.root == LEFT_FOOT
    kinds = {(v.subtask, v.origin, v.shape) for v in scene.volumes}
    assert {(0, "fixed", "fixed"), (0, "path", "cone"), (0, "goal", "sphere")} <= kinds
    cone = next(v for v in scene.volumes if v.shape == "cone" and v.subtask == 0)
    assert cone.size[0] == pytest.approx(0.005) and cone.base == LEFT_FOOT  # argos tilt
    assert any("handrail_3" in rule for rule in scene.acm[0])  # start.attach's allowance
    assert RIGHT_PALM in scene.key_frames and {t.frame for t in scene.traces} >= {RIGHT_PALM}
    position, look_at = scene.framing()
    assert np.linalg.norm(position - look_at) > 1.0


def _goal_in_world(scene: ViewScene) -> np.ndarray:
    """Where the reach's goal sphere is, in the world, at the subtask's start."""
    goal = next(v for v in scene.volumes if v.shape == "sphere" and v.origin == "goal")
    assert goal.base == WAIST and goal.size == (0.03,)
    start = scene.timeline.sample(scene.subtasks[0].start)
    base = scene.timeline.pose(WAIST, start)
    assert base is not None
    return np.asarray((base @ goal.pose)[:3, 3])


def test_an_operation_is_drawn_with_its_plan(first_reach: Planned) -> None:
    p = first_reach
    scene = operation_scene(p.compiled, p.load, p.robot, planned_of(p.plan))
    assert (
        scene.kind == "operation" and scene.robot == "r2c6" and scene.root_link == "r2/robot_base"
    )
    _common(scene, p)
    duration = sum(
        r.trajectory.duration for s in p.plan.subtasks for r in s.segments if r.trajectory
    )
    assert scene.timeline.end == pytest.approx(duration)
    # The links are where forward kinematics puts them, at the start and at the reach's end.
    kin = Kinematics(p.robot)
    kin.update(p.plan.subtasks[0].start)
    assert np.allclose(scene.timeline.pose(RIGHT_PALM, 0), kin.pose(RIGHT_PALM))
    end = scene.timeline.sample(scene.subtasks[0].end)
    kin.update(p.plan.subtasks[0].end)
    assert np.allclose(scene.timeline.pose(RIGHT_PALM, end), kin.pose(RIGHT_PALM), atol=1e-9)
    # The goal sphere is the operation's target, 0.40 0.38 -0.25 in the waist frame, and
    # the planned palm ends inside it.
    kin.update(p.plan.subtasks[0].start)
    expected = kin.pose(WAIST) @ np.array([0.40, 0.38, -0.25, 1.0])
    assert np.allclose(_goal_in_world(scene), expected[:3])
    palm = scene.timeline.pose(RIGHT_PALM, end)
    assert palm is not None and np.linalg.norm(palm[:3, 3] - expected[:3]) <= 0.03 + 1e-6
    # The handrail's frames ride on it.
    grasp = scene.timeline.pose("handrail_3/grasp", 0)
    foot = scene.timeline.pose(LEFT_FOOT, 0)
    assert grasp is not None and foot is not None and np.allclose(grasp, foot, atol=1e-9)


def test_the_start_alone_when_nothing_is_planned(first_reach: Planned) -> None:
    p = first_reach
    scene = operation_scene(p.compiled, p.load, p.robot, ())
    assert len(scene.timeline.times) == 1 and scene.subtasks == ()
    assert scene.volumes == () and scene.bodies


def test_a_plan_file_is_drawn_as_the_plan_it_holds(first_reach: Planned, tmp_path: Path) -> None:
    p = first_reach
    data = json.loads(plan_json(p.plan, timing=False))
    records = planned_of_file(data, p.compiled)
    scene = operation_scene(p.compiled, p.load, p.robot, records, kind="plan")
    assert scene.kind == "plan"
    _common(scene, p)
    live = operation_scene(p.compiled, p.load, p.robot, planned_of(p.plan))
    assert np.allclose(scene.timeline.times, live.timeline.times)
    assert np.allclose(scene.timeline.poses, live.timeline.poses, atol=1e-9)
    assert np.allclose(_goal_in_world(scene), _goal_in_world(live))


@pytest.mark.parametrize(
    ("data", "message"),
    [
        ([], "not a plan file"),
        ({"operation": "other", "subtasks": []}, "not of the operation 'first-reach'"),
        ({"operation": "first-reach", "subtasks": [{"name": "x"}]}, "cannot be read"),
    ],
)
def test_a_plan_file_of_something_else_is_refused(
    first_reach: Planned, data: object, message: str
) -> None:
    with pytest.raises(PlanFileError, match=message):
        planned_of_file(data, first_reach.compiled)  # type: ignore[arg-type]


def test_a_failed_subtask_is_a_located_note_at_its_start(first_reach: Planned) -> None:
    p = first_reach
    failed = planned_of(p.plan)[0]
    records = (type(failed)(0, "reach", "failed", (), "no_goal: collided", "allow r2/backpack"),)
    scene = operation_scene(p.compiled, p.load, p.robot, records)
    (note,) = scene.notes
    assert note.code == "P201" and "first_reach.yaml:" in note.text and "no_goal" in note.text
    assert [s.status for s in scene.subtasks] == ["failed"]
    assert {v.subtask for v in scene.volumes} == {0}  # its volumes, at where it starts


def test_a_run_log_is_drawn_as_measured(first_reach: Planned, first_reach_log: Path) -> None:
    scene = log_scene(first_reach_log)
    assert scene.kind == "log" and scene.robot == "r2c6" and "first-reach" in scene.title
    _common(scene, first_reach)
    assert scene.missing == ()  # the scene file was found: every volume is drawn
    assert scene.events == ()
    assert scene.tilt is not None and scene.tilt.band == pytest.approx(np.radians(3.0))
    assert len(scene.tilt.times) > 10 and np.all(scene.tilt.values < scene.tilt.band)
    # The measured start is the planned start: the goal sits where the plan put it.
    planned = operation_scene(
        first_reach.compiled, first_reach.load, first_reach.robot, planned_of(first_reach.plan)
    )
    assert np.allclose(_goal_in_world(scene), _goal_in_world(planned), atol=1e-6)
    # /tf chained to the world is forward kinematics of the measured configuration.
    kin = Kinematics(first_reach.robot)
    kin.update(first_reach.plan.subtasks[0].start)
    assert np.allclose(scene.timeline.pose(RIGHT_PALM, 0), kin.pose(RIGHT_PALM), atol=1e-6)


def test_a_file_that_is_no_run_log_is_refused(tmp_path: Path) -> None:
    junk = tmp_path / "junk.mcap"
    junk.write_bytes(b"\x89MCAP0\r\nnot really")
    with pytest.raises(LogInputError, match="r2op run log"):
        log_scene(junk)


def _with_fault(log: Path, out: Path, time: float) -> None:
    """A copy of ``log`` with a collision fault on ``/r2op/fault`` at ``time`` [s]."""
    from mcap.reader import make_reader
    from mcap.writer import Writer

    with log.open("rb") as source, out.open("wb") as target:
        reader, writer = make_reader(source), Writer(target)
        writer.start()
        schemas: dict[int, int] = {}
        channels: dict[str, int] = {}
        for schema, channel, message in reader.iter_messages():
            if channel.topic not in channels:
                assert schema is not None
                if schema.id not in schemas:
                    schemas[schema.id] = writer.register_schema(
                        schema.name, schema.encoding, schema.data
                    )
                channels[channel.topic] = writer.register_channel(
                    channel.topic, channel.message_encoding, schemas[schema.id]
                )
            writer.add_message(channels[channel.topic], message.log_time, message.data, 0)
        unknown = dict.fromkeys(("joint", "value", "limit", "q"))
        fault = {"kind": "collision", "message": "r2/right_palm hit rack", "time": time}
        fault |= {"subtask": "reach", **unknown}
        channel = writer.register_channel("/r2op/fault", "json", 0)
        stamp = round(time * 1e9)
        writer.add_message(channel, stamp, json.dumps(fault).encode(), stamp)
        for attachment in reader.iter_attachments():
            writer.add_attachment(0, 0, attachment.name, attachment.media_type, attachment.data)
        for record in reader.iter_metadata():
            writer.add_metadata(record.name, dict(record.metadata))
        writer.finish()


def test_a_fault_is_an_event_at_its_time(first_reach_log: Path, tmp_path: Path) -> None:
    from r2op.view.server import View

    faulted = tmp_path / "fault.mcap"
    _with_fault(first_reach_log, faulted, 1.0)
    scene = log_scene(faulted)
    (event,) = scene.events
    assert event.time == 1.0 and event.kind == "collision" and "hit rack" in event.text
    view = View(0)
    try:
        view.show(scene)
        view.seek(0.9)
        assert "hit rack" not in view._now.content
        assert not any(label.visible for _, label in view._fault_labels)
        view.seek(1.2)
        assert "⚠ **t = 1.000 s**: collision fault in reach" in view._now.content
        assert all(label.visible for _, label in view._fault_labels)
    finally:
        view.stop()
