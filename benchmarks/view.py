"""Speed of ``r2op view``: opening a CTB run log, scrubbing its timeline, re-planning on save.

Run: ``python benchmarks/view.py [--repeats 5] [--log ctb.mcap] [--screenshot OUT.png]``.
Without ``--log`` the CTB operation is run first (``r2op run``, about a minute) into a
temporary folder. Prints medians over the repeats:

- **open**: ``r2op view LOG --no-browser --port 0`` from the process start to the printed URL
  (Python start-up, imports, reading the log, precomputing every pose, the first drawing);
  and in process, the scene alone (:func:`r2op.view.log.log_scene`) and the first drawing
  (:meth:`View.show`); the baseline in the same process is ``r2op inspect``'s reading of
  the same log (:func:`r2op.run.log_reader.read_log`);
- **scrub**: one step of the slider (:meth:`View._set_time`: every frame's transform, the
  volumes' visibility, the readouts) and the transforms alone, at random times;
- **re-plan on save**: :meth:`OperationSession.update` of the CTB operation after an edit of
  its last subtask (only it is planned again) and after an edit of its first (all are),
  against the first update (everything planned).

``--screenshot OUT.png`` also saves a headless Chromium picture of the view of the log
(the tutorial's, ``docs/images/view.png``). Results: docs/performance.md.
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from r2op.run.log_reader import read_log
from r2op.view.log import log_scene
from r2op.view.screenshot import find_chromium, screenshot, served
from r2op.view.server import View
from r2op.view.session import OperationSession

REPO = Path(__file__).resolve().parents[1]
CTB = REPO / "operations" / "ctb_retrieval.yaml"


def _r2op(*args: str) -> list[str]:
    script = shutil.which("r2op")
    return [script, *args] if script else [sys.executable, "-m", "r2op.cli", *args]


def median_ms(action: Callable[[], object], repeats: int) -> float:
    """The median wall time of ``action`` [ms]."""
    times = []
    for _ in range(repeats):
        began = time.perf_counter()
        action()
        times.append(time.perf_counter() - began)
    return 1000 * statistics.median(times)


def open_seconds(log: Path, repeats: int) -> float:
    """Median seconds from starting ``r2op view`` to its printed URL."""
    times = []
    for _ in range(repeats):
        began = time.perf_counter()
        with served(_r2op("view", str(log), "--no-browser", "--port", "0"), cwd=REPO):
            times.append(time.perf_counter() - began)
    return statistics.median(times)


def scrub_ms(log: Path, steps: int) -> tuple[float, float]:
    """Median milliseconds of a slider step and of the transforms alone."""
    scene = log_scene(log)
    view = View(0)
    try:
        view.show(scene)
        rng = np.random.default_rng(0)
        times = iter(rng.uniform(scene.timeline.start, scene.timeline.end, 2 * steps).tolist())
        step = median_ms(lambda: view._set_time(next(times)), steps)
        samples = iter(rng.integers(0, len(scene.timeline.times), steps).tolist())
        transforms = median_ms(lambda: view.update_transforms(next(samples)), steps)
    finally:
        view.stop()
    return step, transforms


def replan_ms(repeats: int) -> tuple[float, float, float]:
    """Median milliseconds of a session update: the first, after an edit of the last
    subtask, after an edit of the first."""
    with tempfile.TemporaryDirectory() as folder:
        copy = Path(folder) / CTB.name
        shutil.copytree(CTB.parent / "scenes", Path(folder) / "scenes")
        text = CTB.read_text()
        last_edit = text + "    planner: {time_limit: 9.0}\n"
        name = "name: approach-rack\n"
        first_edit = text.replace(name, name + "    planner: {time_limit: 9.0}\n", 1)
        assert first_edit != text

        def fresh() -> None:
            copy.write_text(text)
            OperationSession(copy).update()

        first = median_ms(fresh, repeats)
        session = OperationSession(copy)
        copy.write_text(text)
        session.update()
        edits = []
        for edited in (last_edit, first_edit):

            def update(edited: str = edited) -> None:
                copy.write_text(edited)
                session.update()
                copy.write_text(text)
                session.update()

            edits.append(median_ms(update, repeats) / 2)
    return first, edits[0], edits[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--log", type=Path, help="a CTB run log (default: run it now)")
    parser.add_argument("--screenshot", type=Path, help="save a picture of the view here")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        log = args.log
        if log is None:
            log = Path(folder) / "ctb.mcap"
            subprocess.run(_r2op("-q", "run", str(CTB), "--log", str(log)), cwd=REPO, check=True)
        log = log.resolve()
        steps = 200
        print(f"CTB run log {log.name}: {len(read_log(log).subtasks)} subtasks")
        print(f"open, r2op view to its URL:  {open_seconds(log, args.repeats):.2f} s")
        print(
            f"  scene (log_scene):         {median_ms(lambda: log_scene(log), args.repeats):.0f} ms"
        )
        print(
            f"  baseline, read_log:        {median_ms(lambda: read_log(log), args.repeats):.0f} ms"
        )

        def first_drawing() -> None:
            view = View(0)
            try:
                view.show(scene)
            finally:
                view.stop()

        scene = log_scene(log)
        print(f"  first drawing (View.show): {median_ms(first_drawing, args.repeats):.0f} ms")
        samples = len(scene.timeline.times)
        print(f"  drawn:                     {len(scene.bodies)} bodies, {samples} samples")
        step, transforms = scrub_ms(log, steps)
        print(f"scrub, one slider step:      {step:.2f} ms (transforms alone {transforms:.2f} ms)")
        first, last, all_ = replan_ms(args.repeats)
        print(
            f"re-plan on save, first:      {first:.0f} ms (validate, compile, plan all, draw data)"
        )
        print(f"  last subtask edited:       {last:.0f} ms")
        print(f"  first subtask edited:      {all_:.0f} ms")
        if args.screenshot is not None:
            browser = find_chromium()
            if browser is None:
                raise SystemExit("no chromium on the PATH")
            command = _r2op("view", str(log), "--no-browser", "--port", "0", "--time", "12")
            with served(command, cwd=REPO) as url:
                screenshot(url, args.screenshot.resolve(), browser=browser, size=(1400, 860))
            print(f"wrote {args.screenshot}")


if __name__ == "__main__":
    main()
