"""The browser view: a viser server drawing a :class:`~r2op.view.model.ViewScene`.

The 3D scene has one node per frame that carries something (a body, axes, a volume), posed
in the world; bodies and volumes are its children, so a scrub of the timeline only sets
those nodes' transforms, read from arrays computed once per scene (:class:`_Poses`). The
panel on the right holds the timeline (a slider with a mark per subtask start, and play),
what runs at that time (the subtask, its root, the ARGOS tilt against its band, a fault),
the subtask's constraint volumes and ACM changes, the selected frame's pose (in the world,
and relative to the robot's root link and to the subtask's root), the diagnostics with a
button per frame they name, and what could not be drawn.
"""

from __future__ import annotations

import contextlib
import io
import math
import threading
import time
from collections.abc import Callable, Collection
from dataclasses import dataclass
from typing import Any

import numpy as np
import viser
from viser.transforms import SO3

from r2op.robot.graph import WORLD
from r2op.view.meshes import cone, merged
from r2op.view.model import Body, FloatArray, ViewScene, Volume

HIDEABLE = ("robot", "scene", "volumes")
"""What ``--hide`` can leave out of the drawing."""
PLAY_RATE = 30.0
"""Frames per second while playing [Hz]."""
_COLOURS = {"fixed": (230, 60, 60), "path": (70, 130, 255), "goal": (40, 190, 90)}
_TRACE = (240, 150, 40)


def _rgb(colour: tuple[float, ...]) -> tuple[int, int, int]:
    return (round(colour[0] * 255), round(colour[1] * 255), round(colour[2] * 255))


def _pose_text(pose: FloatArray) -> str:
    x, y, z = pose[:3, 3]
    rotation = SO3.from_matrix(pose[:3, :3])
    roll, pitch, yaw = np.degrees(
        [
            rotation.compute_roll_radians(),
            rotation.compute_pitch_radians(),
            rotation.compute_yaw_radians(),
        ]
    )
    return f"xyz {x:+.3f} {y:+.3f} {z:+.3f} m · rpy {roll:+.1f} {pitch:+.1f} {yaw:+.1f}°"


@dataclass(frozen=True)
class _Poses:
    """Positions (n, k, 3) and ``wxyz`` quaternions (n, k, 4) of the drawn frames."""

    frames: tuple[str, ...]
    positions: FloatArray
    wxyz: FloatArray


class View:
    """A viser server showing one scene at a time (:meth:`show` replaces it).

    Args:
        port: the TCP port, on 127.0.0.1 only (the next free one when it is taken; 0: any).
        hide: what to leave out (:data:`HIDEABLE`).

    Raises:
        OSError: no port could be bound.
        ValueError: ``hide`` names something else.

    viser prints a banner when it starts and a line when it stops, on standard output;
    both are left out, so that ``r2op view`` prints only its own lines.
    """

    def __init__(self, port: int, hide: Collection[str] = ()) -> None:
        unknown = set(hide) - set(HIDEABLE)
        if unknown:
            raise ValueError(f"cannot hide {sorted(unknown)}: only {', '.join(HIDEABLE)}")
        self.hide = frozenset(hide)
        with contextlib.redirect_stdout(io.StringIO()):
            self.server = viser.ViserServer(host="127.0.0.1", port=port, verbose=False)
        self.server.scene.set_up_direction("+z")
        self._lock = threading.RLock()
        self._scene: ViewScene | None = None
        self._nodes: dict[str, Any] = {}
        self._volumes: dict[int, list[Any]] = {}
        self._fault_labels: list[tuple[float, Any]] = []
        self._handles: list[Any] = []  # top-level nodes: removing one removes its children
        self._bodies: list[Any] = []
        self._gui: list[Any] = []
        self._poses = _Poses((), np.zeros((1, 0, 3)), np.zeros((1, 0, 4)))
        self._sample = -1
        self._subtask = -2
        self._selected: str | None = None
        self._time: Any = None
        self._play: Any = None
        self._now: Any = None
        self._details: Any = None
        self._frame_choice: Any = None
        self._frame_text: Any = None
        self._selection: Any = None
        self._stopping = threading.Event()
        self._player = threading.Thread(target=self._run_player, daemon=True)
        self._player.start()

    @property
    def port(self) -> int:
        """The port it serves on."""
        return int(self.server.get_port())

    # ------------------------------------------------------------------ the scene

    def show(self, scene: ViewScene, *, frame_camera: bool = True) -> None:
        """Draw ``scene`` instead of what was shown (the camera is framed on it when
        ``frame_camera``; a re-plan keeps the user's camera and the slider's time)."""
        with self._lock, self.server.atomic():
            kept = None if frame_camera or self._time is None else float(self._time.value)
            for handle in (*self._handles, *self._gui):
                handle.remove()
            self._handles, self._gui, self._nodes, self._volumes = [], [], {}, {}
            self._bodies = []
            self._fault_labels = []
            self._scene, self._sample, self._subtask = scene, -1, -2
            if frame_camera:
                position, look_at = scene.framing()
                self.server.initial_camera.position = tuple(position)
                self.server.initial_camera.look_at = tuple(look_at)
                for client in self.server.get_clients().values():
                    client.camera.position = tuple(position)
                    client.camera.look_at = tuple(look_at)
            self._draw(scene)
            self._build_gui(scene)
            self._set_time(scene.timeline.start)
            if kept is not None:
                self.seek(kept)

    def _node(self, frame: str) -> Any:
        """The scene node of ``frame`` (created on first use, axes on key frames)."""
        node = self._nodes.get(frame)
        if node is None:
            assert self._scene is not None
            axes = frame in self._scene.key_frames
            node = self.server.scene.add_frame(
                f"/frames/{len(self._nodes)}",
                show_axes=axes,
                axes_length=0.08,
                axes_radius=0.004,
            )
            node.on_click(self._selects(frame))
            self._nodes[frame] = node
            self._handles.append(node)
        return node

    def _draw(self, scene: ViewScene) -> None:
        grid = self.server.scene.add_grid("/grid", width=6.0, height=6.0, cell_size=0.25)
        self._handles.append(grid)
        for frame in scene.key_frames:
            if scene.timeline.slot(frame) is not None:
                self._node(frame)
        for body in scene.bodies:
            if ("robot" if body.kind == "robot" else "scene") not in self.hide:
                self._draw_body(body)
        if "volumes" not in self.hide:
            for k, volume in enumerate(scene.volumes):
                self._draw_volume(k, volume)
        for trace in scene.traces:
            if len(trace.points) > 1:
                points = np.stack([trace.points[:-1], trace.points[1:]], axis=1)
                self._handles.append(
                    self.server.scene.add_line_segments(
                        f"/traces/{len(self._handles)}", points, _TRACE, thickness=0.003
                    )
                )
        for k, event in enumerate(scene.events):
            label = self.server.scene.add_label(f"/faults/{k}", f"⚠ {event.text}", visible=False)
            self._fault_labels.append((event.time, label))
            self._handles.append(label)
        self._selection = self.server.scene.add_frame(
            "/selected", axes_length=0.15, axes_radius=0.008, visible=False
        )
        self._handles.append(self._selection)
        frames = tuple(self._nodes)
        slots = [scene.timeline.slot(f) for f in frames]
        poses = scene.timeline.poses[:, [s for s in slots if s is not None]]
        self._poses = _Poses(
            frames,
            poses[..., :3, 3].copy(),
            np.asarray(SO3.from_matrix(poses[..., :3, :3]).wxyz, dtype=np.float64),
        )

    def _draw_body(self, body: Body) -> None:
        if self._scene is None or self._scene.timeline.slot(body.frame) is None:
            return
        node = self._node(body.frame)
        vertices, triangles = merged(body.geometry)
        colour = body.geometry[0].colour
        mesh = self.server.scene.add_mesh_simple(
            f"{node.name}/body",
            vertices.astype(np.float32),
            triangles.astype(np.uint32),
            color=_rgb(colour),
            opacity=colour[3] if colour[3] < 1.0 else None,
        )
        mesh.on_click(self._selects(body.frame))
        self._bodies.append(mesh)

    def _draw_volume(self, k: int, volume: Volume) -> None:
        assert self._scene is not None
        parent = "/world" if volume.base == WORLD else None
        if parent is None:
            if self._scene.timeline.slot(volume.base) is None:
                return
            parent = self._node(volume.base).name
        name = f"{parent}/volume{k}"
        colour = _COLOURS.get(volume.origin, _COLOURS["path"])
        position = tuple(volume.pose[:3, 3])
        orientation = tuple(SO3.from_matrix(volume.pose[:3, :3]).wxyz)
        scene = self.server.scene
        common: dict[str, Any] = {"position": position, "wxyz": orientation, "visible": False}
        handle: Any
        if volume.shape == "box":
            x, y, z = volume.size
            handle = scene.add_box(name, colour, (x, y, z), opacity=0.25, **common)
        elif volume.shape in ("sphere", "fixed"):
            opacity = 0.6 if volume.shape == "fixed" else 0.25
            handle = scene.add_icosphere(name, volume.size[0], colour, opacity=opacity, **common)
        elif volume.shape == "cylinder":
            radius, length = volume.size
            handle = scene.add_cylinder(name, radius, length, colour, opacity=0.25, **common)
        else:
            if volume.shape == "cone":
                vertices, triangles = cone(*volume.size)
            else:
                assert volume.vertices is not None and volume.triangles is not None
                vertices, triangles = volume.vertices, volume.triangles
            handle = scene.add_mesh_simple(
                name,
                vertices.astype(np.float32),
                triangles.astype(np.uint32),
                color=colour,
                opacity=0.3,
                side="double",
                **common,
            )
        drawn = [handle]
        if volume.shape == "fixed":  # inside the link's own shapes: a label shows it
            drawn.append(
                scene.add_label(f"{name}_label", "fixed", position=position, visible=False)
            )
        self._volumes.setdefault(volume.subtask, []).extend(drawn)
        if parent == "/world":
            self._handles.extend(drawn)

    # ------------------------------------------------------------------ the panel

    def _build_gui(self, scene: ViewScene) -> None:
        gui = self.server.gui
        add = self._gui.append
        add(gui.add_markdown(f"**{scene.title}**  \n{scene.kind} · robot {scene.robot}"))
        timeline = scene.timeline
        marks = tuple((round(s.start, 3), str(s.index + 1)) for s in scene.subtasks)
        span = max(timeline.end - timeline.start, 1e-3)
        self._time = gui.add_slider(
            "time [s]",
            min=round(timeline.start, 3),
            max=round(timeline.start + span, 3),
            step=0.02,
            initial_value=round(timeline.start, 3),
            marks=marks or None,
        )
        self._time.on_update(lambda _: self._set_time(float(self._time.value)))
        add(self._time)
        self._play = gui.add_checkbox("play", False)
        add(self._play)
        self._now = gui.add_markdown("")
        add(self._now)
        folder = gui.add_folder("subtask: volumes and ACM")
        add(folder)
        with folder:  # (removing a folder removes what is in it)
            self._details = gui.add_markdown("")
        folder = gui.add_folder("frame (click a link, an object or axes)")
        add(folder)
        with folder:
            choices = ("—", *sorted(timeline.frames))
            self._frame_choice = gui.add_dropdown("frame", choices, initial_value="—")
            self._frame_choice.on_update(self._chosen)
            self._frame_text = gui.add_markdown("")
        if scene.tilt is not None:
            folder = gui.add_folder("ARGOS tilt")
            add(folder)
            with folder:
                tilt = scene.tilt
                band = np.full(len(tilt.times), tilt.band if tilt.band is not None else np.nan)
                gui.add_uplot(
                    (tilt.times, tilt.values, band),
                    (
                        {"label": "time [s]"},
                        {"label": f"{tilt.name} [rad]", "stroke": "#1f6feb", "width": 1.5},
                        {"label": "band [rad]", "stroke": "#d1242f", "dash": (6.0, 4.0)},
                    ),
                    aspect=2.0,
                )
        if scene.notes:
            self._build_notes(scene)
        if scene.missing:
            folder = gui.add_folder("not drawn", expand_by_default=False)
            add(folder)
            with folder:
                gui.add_markdown("\n".join(f"- {m}" for m in scene.missing))

    def _build_notes(self, scene: ViewScene) -> None:
        gui = self.server.gui
        folder = gui.add_folder(f"diagnostics ({len(scene.notes)})")
        self._gui.append(folder)
        with folder:
            for note in scene.notes:
                hint = f"  \nhelp: {note.hint}" if note.hint else ""
                text = f"**{note.severity}[{note.code}]** {note.text}{hint}"
                gui.add_markdown(text)
                for frame in note.frames:
                    gui.add_button(f"show {frame}").on_click(self._selects(frame))

    # ------------------------------------------------------------------ interaction

    def _chosen(self, _: object) -> None:
        value = str(self._frame_choice.value)
        if value != "—" and value != self._selected:
            self.select(value)

    def _selects(self, frame: str) -> Callable[[Any], None]:
        """A click callback that selects ``frame``."""
        return lambda _: self.select(frame)

    def select(self, frame: str) -> None:
        """Show ``frame``'s name and pose, and mark it in the scene."""
        with self._lock:
            self._selected = frame
            if self._frame_choice is not None and self._frame_choice.value != frame:
                self._frame_choice.value = frame
            self._show_selection()

    def _show_selection(self) -> None:
        scene, frame = self._scene, self._selected
        if scene is None or frame is None or self._sample < 0:
            return
        pose = scene.timeline.pose(frame, self._sample)
        if pose is None:
            self._frame_text.content = f"`{frame}` has no pose here"
            self._selection.visible = False
            return
        lines = [f"**{frame}**", f"in world: {_pose_text(pose)}"]
        subtask = scene.subtask_at(float(scene.timeline.times[self._sample]))
        roots = dict.fromkeys(
            r for r in (scene.root_link, subtask.root if subtask else None) if r is not None
        )
        for root in roots:
            root_pose = scene.timeline.pose(root, self._sample)
            if root_pose is not None and root != frame:
                relative = np.linalg.inv(root_pose) @ pose
                kind = "robot root" if root == scene.root_link else "subtask root"
                lines.append(f"in {root} ({kind}): {_pose_text(relative)}")
        self._frame_text.content = "  \n".join(lines)
        self._selection.position = tuple(pose[:3, 3])
        self._selection.wxyz = tuple(SO3.from_matrix(pose[:3, :3]).wxyz)
        self._selection.visible = True

    def seek(self, value: float) -> None:
        """Move the slider, and everything with it, to ``value`` [s] (clamped to the
        timeline)."""
        with self._lock:
            if self._time is None:
                return
            value = min(max(value, float(self._time.min)), float(self._time.max))
            self._time.value = value
            self._set_time(value)

    def _set_time(self, value: float) -> None:
        """Move everything to the sample at ``value`` [s]: the nodes' transforms, the
        subtask's volumes, the panel's readouts."""
        with self._lock:
            scene = self._scene
            if scene is None:
                return
            sample = scene.timeline.sample(value)
            if sample == self._sample:
                return
            self.update_transforms(sample)
            now = float(scene.timeline.times[sample])
            subtask = scene.subtask_at(now)
            index = -1 if subtask is None else subtask.index
            if index != self._subtask:
                for k, handles in self._volumes.items():
                    for handle in handles:
                        handle.visible = k == index
                self._subtask = index
                self._details.content = self._subtask_text(index)
            for at, label in self._fault_labels:
                label.visible = now >= at - 1e-9
                if label.visible:
                    root = scene.timeline.pose(scene.root_link, sample)
                    if root is not None:
                        label.position = tuple(root[:3, 3] + np.array([0.0, 0.0, 0.4]))
            self._now.content = self._now_text(now)
            self._show_selection()

    def update_transforms(self, sample: int) -> None:
        """Set every frame node to its pose at ``sample`` (all in one message batch)."""
        with self._lock, self.server.atomic():
            positions, turns = self._poses.positions[sample], self._poses.wxyz[sample]
            for k, frame in enumerate(self._poses.frames):
                node = self._nodes[frame]
                node.position = positions[k]
                node.wxyz = turns[k]
            self._sample = sample

    def _now_text(self, now: float) -> str:
        assert self._scene is not None
        scene = self._scene
        subtask = scene.subtask_at(now)
        lines = [f"t = {now:.2f} s"]
        if subtask is not None:
            root = f", root {subtask.root}" if subtask.root else ""
            lines.append(
                f"subtask {subtask.index + 1}/{len(scene.subtasks)} **{subtask.name}** "
                f"[{subtask.status}]{root}"
            )
            if subtask.message and subtask.status != "ok":
                lines.append(subtask.message)
        if scene.tilt is not None and len(scene.tilt.times):
            k = min(
                int(np.searchsorted(scene.tilt.times, now, side="right")), len(scene.tilt.times)
            )
            value = float(scene.tilt.values[max(k - 1, 0)])
            band = scene.tilt.band
            against = f" of its {band:.4f} rad band" if band is not None else ""
            lines.append(f"ARGOS tilt {value:.4f} rad{against}")
        for event in scene.events:
            if now >= event.time - 1e-9:
                lines.append(f"⚠ **t = {event.time:.3f} s**: {event.text}")
        return "  \n".join(lines)

    def _subtask_text(self, index: int) -> str:
        assert self._scene is not None
        scene = self._scene
        volumes = [v for v in scene.volumes if v.subtask == index]
        lines = [f"- {v.origin}: {v.label} ({v.shape})" for v in volumes]
        acm = scene.acm.get(index, ())
        if acm:
            lines.append("\nACM changes in force:")
            lines += [f"- {rule}" for rule in acm]
        return "\n".join(lines) or "nothing constrained"

    def _run_player(self) -> None:
        """Advance the slider while ``play`` is ticked (wall-clock pace)."""
        last = time.perf_counter()
        clock: float | None = None  # the unrounded time played to (the slider shows 0.02 s steps)
        while not self._stopping.wait(1.0 / PLAY_RATE):
            now = time.perf_counter()
            step, last = now - last, now
            with self._lock:
                slider, play = self._time, self._play
                if slider is None or play is None or not play.value:
                    clock = None
                    continue
                shown = float(slider.value)
                if clock is None or abs(shown - math.floor(clock / 0.02) * 0.02) > 1e-9:
                    clock = shown  # started, or the slider was moved by hand
                clock += step
                if clock > slider.max:
                    clock = slider.min
                slider.value = math.floor(clock / 0.02) * 0.02  # its on_update draws the time

    def stop(self) -> None:
        """Stop the player and the server."""
        self._stopping.set()
        self._player.join(timeout=1.0)
        with contextlib.redirect_stdout(io.StringIO()):
            self.server.stop()
