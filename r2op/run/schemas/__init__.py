"""JSON Schemas (draft 2020-12) of the messages r2op writes to its run logs.

Each MCAP channel of a run log carries JSON messages; its schema record holds one of these
schemas as JSON text (``encoding = "jsonschema"``) under the schema's name. For the Foxglove
types the name is Foxglove's (``foxglove.FrameTransforms``, …) so Foxglove recognises the
channel; the schema itself is r2op's own, describing exactly the fields r2op writes (the test
suite checks every message against Foxglove's official schemas too). The robot description
is named ``std_msgs/String``, the ROS type whose topics Foxglove's URDF layer reads. Times
are ``{"sec", "nsec"}`` on the simulation clock.
"""

from __future__ import annotations

import json
from typing import Any, get_args

from r2op.run.backend import FaultKind
from r2op.run.messages import SubtaskEvent, SubtaskStatus

Schema = dict[str, Any]
DIALECT = "https://json-schema.org/draft/2020-12/schema"


def _object(properties: dict[str, Schema], **extra: Any) -> Schema:
    return {"type": "object", "properties": properties, "required": list(properties), **extra}


def _numbers(*names: str) -> Schema:
    return _object({n: {"type": "number"} for n in names})


TIME: Schema = _object(
    {
        "sec": {"type": "integer", "minimum": 0},
        "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999},
    },
    title="time",
)
DURATION: Schema = _object(
    {"sec": {"type": "integer"}, "nsec": {"type": "integer", "minimum": 0}}, title="duration"
)
VECTOR3 = _numbers("x", "y", "z")
QUATERNION = _numbers("x", "y", "z", "w")
COLOR = _numbers("r", "g", "b", "a")
POSE = _object({"position": VECTOR3, "orientation": QUATERNION})


def _array(items: Schema) -> Schema:
    return {"type": "array", "items": items}


def _root(title: str, description: str, body: Schema) -> Schema:
    return {"$schema": DIALECT, "title": title, "description": description, **body}


FRAME_TRANSFORMS = _root(
    "foxglove.FrameTransforms",
    "Poses of frames relative to their parents (r2op: every link and object)",
    _object(
        {
            "transforms": _array(
                _object(
                    {
                        "timestamp": TIME,
                        "parent_frame_id": {"type": "string"},
                        "child_frame_id": {"type": "string"},
                        "translation": VECTOR3,
                        "rotation": QUATERNION,
                    }
                )
            )
        }
    ),
)

JOINT_STATES = _root(
    "foxglove.JointStates",
    "Joint positions [rad] and velocities [rad/s]",
    _object(
        {
            "timestamp": TIME,
            "joints": _array(
                {
                    "type": "object",
                    "properties": {
                        "name": {"type": "string"},
                        "position": {"type": "number"},
                        "velocity": {"type": "number"},
                    },
                    "required": ["name", "position"],
                }
            ),
        }
    ),
)

_PRIMITIVE = _object({"pose": POSE, "size": VECTOR3, "color": COLOR})
_CYLINDER = _object(
    {
        "pose": POSE,
        "size": VECTOR3,
        "bottom_scale": {"type": "number"},
        "top_scale": {"type": "number"},
        "color": COLOR,
    }
)
_ENTITY = _object(
    {
        "timestamp": TIME,
        "frame_id": {"type": "string"},
        "id": {"type": "string"},
        "lifetime": DURATION,
        "frame_locked": {"type": "boolean"},
        "metadata": _array(_object({"key": {"type": "string"}, "value": {"type": "string"}})),
        "arrows": {"type": "array", "maxItems": 0},
        "cubes": _array(_PRIMITIVE),
        "spheres": _array(_PRIMITIVE),
        "cylinders": _array(_CYLINDER),
        "lines": {"type": "array", "maxItems": 0},
        "triangles": _array(
            _object(
                {
                    "pose": POSE,
                    "points": _array(VECTOR3),
                    "color": COLOR,
                    "colors": {"type": "array", "maxItems": 0},
                    "indices": _array({"type": "integer", "minimum": 0}),
                }
            )
        ),
        "texts": {"type": "array", "maxItems": 0},
        "models": {"type": "array", "maxItems": 0},
    }
)
SCENE_UPDATE = _root(
    "foxglove.SceneUpdate",
    "Scene entities (handrails, rack, bags, robot collision shapes) to add or replace",
    _object(
        {
            "deletions": _array(
                _object({"timestamp": TIME, "type": {"enum": [0, 1]}, "id": {"type": "string"}})
            ),
            "entities": _array(_ENTITY),
        }
    ),
)

LOG = _root(
    "foxglove.Log",
    "A log message (levels: 1 debug, 2 info, 3 warning, 4 error, 5 fatal)",
    _object(
        {
            "timestamp": TIME,
            "level": {"enum": [0, 1, 2, 3, 4, 5]},
            "message": {"type": "string"},
            "name": {"type": "string"},
            "file": {"type": "string"},
            "line": {"type": "integer", "minimum": 0},
        }
    ),
)

ROBOT_DESCRIPTION = _root(
    "std_msgs/String",
    "The robot's URDF, its collision model drawn as visuals (ROS std_msgs/String's shape: "
    "the schema name Foxglove's URDF layer takes a topic of)",
    _object({"data": {"type": "string", "description": "URDF XML text"}}),
)

_NULLABLE_NUMBER = {"type": ["number", "null"]}
_NULLABLE_STRING = {"type": ["string", "null"]}

SUBTASK = _root(
    "r2op.SubtaskEvent",
    "Start and end of a subtask, and the end of the run (event run_end, subtask empty)",
    _object(
        {
            "timestamp": TIME,
            "subtask": {"type": "string"},
            "index": {"type": "integer", "minimum": -1},
            "event": {"enum": list(get_args(SubtaskEvent))},
            "status": {"enum": list(get_args(SubtaskStatus))},
            "message": {"type": "string"},
            "duration": {"type": "number", "minimum": 0, "description": "[s]"},
        }
    ),
)

PLAN = _root(
    "r2op.Plan",
    "The planned trajectory of a subtask (pinocchio layout; times [s], q, v)",
    _object(
        {
            "timestamp": TIME,
            "subtask": {"type": "string"},
            "joint_names": _array({"type": "string"}),
            "times": _array({"type": "number"}),
            "q": _array(_array({"type": "number"})),
            "v": {"type": ["array", "null"], "items": _array({"type": "number"})},
        }
    ),
)

CONSTRAINTS = _root(
    "r2op.ConstraintErrors",
    "Constraint errors at one sample of a subtask (value and tolerance in the unit given)",
    _object(
        {
            "timestamp": TIME,
            "subtask": {"type": "string"},
            "errors": _array(
                _object(
                    {
                        "name": {"type": "string"},
                        "value": {"type": "number"},
                        "tolerance": _NULLABLE_NUMBER,
                        "unit": {"type": "string"},
                    }
                )
            ),
        }
    ),
)

FAULT = _root(
    "r2op.Fault",
    "A fault that stopped or refused a motion",
    _object(
        {
            "timestamp": TIME,
            "kind": {"enum": list(get_args(FaultKind))},
            "message": {"type": "string"},
            "time": {"type": "number", "description": "[s]"},
            "subtask": {"type": "string"},
            "joint": _NULLABLE_STRING,
            "value": _NULLABLE_NUMBER,
            "limit": _NULLABLE_NUMBER,
            "q": {"type": ["array", "null"], "items": {"type": "number"}},
        }
    ),
)

CHECKPOINT = _root(
    "r2op.Checkpoint",
    "The measured world after a completed subtask: where `r2op run --resume` continues",
    _object(
        {
            "timestamp": TIME,
            "subtask": {"type": "string"},
            "index": {"type": "integer", "minimum": 0},
            "q": _array({"type": "number"}),
            "holds": _array(
                _object(
                    {
                        "link": {"type": "string"},
                        "object": {"type": "string"},
                        "grasp": {"type": "string"},
                        "pose": _array(_array({"type": "number"})),
                    }
                )
            ),
            "grips": _array(
                _object(
                    {
                        "link": {"type": "string"},
                        "object": {"type": "string"},
                        "grasp": {"type": "string"},
                    }
                )
            ),
            "attached": _array(
                _object(
                    {
                        "object": {"type": "string"},
                        "link": {"type": "string"},
                        "link_to_object": _array(_array({"type": "number"})),
                    }
                )
            ),
            "object_poses": {"type": "object"},
        }
    ),
)

BY_NAME: dict[str, Schema] = {
    s["title"]: s
    for s in (
        FRAME_TRANSFORMS,
        JOINT_STATES,
        SCENE_UPDATE,
        LOG,
        ROBOT_DESCRIPTION,
        SUBTASK,
        PLAN,
        CONSTRAINTS,
        FAULT,
        CHECKPOINT,
    )
}
"""Every schema, by name."""


def schema_text(name: str) -> bytes:
    """The schema ``name`` as compact JSON text, for an MCAP schema record."""
    return json.dumps(BY_NAME[name], separators=(",", ":"), sort_keys=True).encode()
