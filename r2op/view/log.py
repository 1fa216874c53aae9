"""The :class:`~r2op.view.model.ViewScene` of a run log: what the robot did, as measured.

Everything comes from the log (:mod:`r2op.run.log`): the bodies from ``/scene`` (the
objects and the robot's collision shapes), the measured poses from ``/tf`` and
``/tf_static``, the subtasks from ``/r2op/subtask``, faults from ``/r2op/fault``, the ARGOS
tilt and its band from ``/r2op/constraints``, and the constraint volumes from the compiled
operation stored in the log (``compiled.json``). The one thing a log does not store is the
scene file, whose object frames (``handrail_4/above``) some constraints are relative to: it
is looked for where the operation was (the compiled ``file``, from the current folder or
the log's), read with the operation text the log stores; without it those volumes are
listed as not drawn.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from r2op.errors import R2opError
from r2op.view.model import Event, FloatArray, Series, SubtaskSpan, ViewScene
from r2op.view.operation import traces_of
from r2op.view.poses import timeline_of_transforms
from r2op.view.shapes import bodies_of
from r2op.view.volumes import acm_changes, key_frames, subtask_volumes

TILT = "argos tilt"
_TOPICS = ("/tf", "/tf_static", "/scene", "/r2op/fault", "/r2op/constraints")


class LogInputError(R2opError):
    """A file that is not an r2op run log, or one that holds nothing to show."""


def _attachment(summary: Any, name: str) -> bytes | None:
    return next((a.data for a in summary.attachments if a.name == name), None)


def _scene_offsets(
    summary: Any, compiled: dict[str, Any], log: Path
) -> tuple[dict[str, tuple[str, FloatArray]], Path | None]:
    """The object frames of the run's scene and the operation's folder, when the scene
    can be found (see the module docstring); else nothing."""
    from r2op.language.load import load_operation_text
    from r2op.view.poses import object_frame_offsets

    given = Path(str(compiled.get("file", "")))
    texts = [a for a in summary.attachments if a.media_type == "application/yaml"]
    operation = next((a for a in texts if a.name != "robot.yaml"), None)
    if operation is None or not given.name:
        return {}, None
    places = [given] if given.is_absolute() else [Path.cwd() / given, log.parent / given]
    for place in places:
        folder = place.parent
        if not folder.is_dir():
            continue
        loaded = load_operation_text(operation.data, str(place), base_dir=folder)
        if loaded.scene is not None or (loaded.operation is not None and loaded.objects()):
            return object_frame_offsets(loaded.objects()), folder
    return {}, None


def log_scene(path: Path) -> ViewScene:
    """The scene of the run log at ``path``.

    Raises:
        LogInputError: it is not an r2op run log (no ``r2op.run`` metadata, not MCAP), or
            it holds no robot description or no measured state.
    """
    from r2op.robot.description import RobotDescription
    from r2op.run.log_reader import iter_messages, read_log

    try:
        summary = read_log(path)
    except Exception as error:  # not an MCAP file at all
        raise LogInputError(f"{path} is not a readable r2op run log: {error}") from error
    if "r2op.run" not in summary.metadata:
        why = f" ({summary.problem})" if summary.problem else ""
        raise LogInputError(f"{path} is not an r2op run log: it has no r2op.run metadata{why}")
    compiled_text, robot_text = (
        _attachment(summary, "compiled.json"),
        _attachment(summary, "robot.yaml"),
    )
    if compiled_text is None or robot_text is None:
        raise LogInputError(f"{path} holds no compiled operation or robot description")
    compiled = json.loads(compiled_text)
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    description = RobotDescription.model_validate(yaml.load(robot_text, Loader=loader))
    tf: list[tuple[float, list[dict[str, Any]]]] = []
    static: list[dict[str, Any]] = []
    entities: list[dict[str, Any]] = []
    faults: list[Event] = []
    tilt: list[tuple[float, float, float | None]] = []
    for message in iter_messages(path, _TOPICS):
        if message.topic == "/tf":
            tf.append((message.time, message.data["transforms"]))
        elif message.topic == "/tf_static":
            static += message.data["transforms"]
        elif message.topic == "/scene":
            entities += message.data["entities"]
        elif message.topic == "/r2op/fault":
            data = message.data
            text = f"{data['kind']} fault in {data.get('subtask') or '—'}: {data['message']}"
            faults.append(Event(float(data["time"]), str(data["kind"]), text))
        else:
            for item in message.data["errors"]:
                if item["name"] == TILT:
                    tilt.append((message.time, float(item["value"]), item["tolerance"]))
    if not tf:
        raise LogInputError(f"{path} holds no measured state (no /tf message)")
    offsets, folder = _scene_offsets(summary, compiled, path)
    times = [t for t, _ in tf]
    timeline = timeline_of_transforms(times, [m for _, m in tf], static, offsets)
    kinds = {int(s["index"]): s for s in compiled["subtasks"]}
    spans = []
    for outcome in summary.subtasks:
        data = kinds.get(outcome.index, {})
        root = data.get("root", {}).get("frame") if data else None
        end = outcome.end if outcome.end is not None else summary.end_time
        status = outcome.status
        spans.append(
            SubtaskSpan(
                outcome.index, outcome.name, str(data.get("kind", "")), status,
                outcome.start, end, root, outcome.message,
            )
        )  # fmt: skip
    volumes, unknown = subtask_volumes(compiled, spans, timeline, folder)
    missing = list(unknown)
    if folder is None:
        missing.insert(
            0,
            f"the scene file of {compiled.get('file')} was not found: object frames are not drawn",
        )
    tips = tuple(dict.fromkeys(e.tip for e in description.end_effectors.values()))
    series = None
    if tilt:
        band = next((b for _, _, b in tilt if b is not None), None)
        values = np.array([v for _, v, _ in tilt])
        series = Series(TILT, np.array([t for t, _, _ in tilt]), values, band)
    run = summary.run
    return ViewScene(
        title=f"{run.get('operation', '')} run ({path.name}, seed {run.get('seed') or '—'})",
        kind="log",
        robot=description.name,
        root_link=description.base,
        bodies=bodies_of(entities),
        timeline=timeline,
        subtasks=tuple(spans),
        volumes=tuple(volumes),
        acm=acm_changes(compiled),
        key_frames=tuple(dict.fromkeys((*tips, *key_frames(compiled)))),
        events=tuple(faults),
        tilt=series,
        traces=traces_of(timeline.frames, timeline.poses, tips),
        missing=tuple(missing),
    )
