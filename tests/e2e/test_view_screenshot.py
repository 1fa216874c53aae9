"""``r2op view`` as a person looks at it: a headless Chromium screenshot of a run log's view.

The robot is drawn in its collision colour (light blue, ``r2op.robot.visual_urdf.COLOUR``),
which nothing else in the scene has. The test counts such pixels in the 3D area (left of
the panel, below the browser's notice of software WebGL) in three pictures: a blank page,
the view, and the view with ``--hide robot``. The view must differ from the blank page, and
hold many times the robot-coloured pixels of the view without the robot.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import pytest

from r2op.view.screenshot import find_chromium, screenshot, served
from tests.cli.cli_helpers import r2op_command

REPO = Path(__file__).resolve().parents[2]
PANEL = 340
"""Width of the view's panel on the right [px]."""
NOTICE = (170, 330)
"""Height and width of the browser's software-WebGL notice at the top left [px]."""

pytestmark = pytest.mark.slow


def _view_pixels(png: Path) -> np.ndarray:
    """The 3D area of a screenshot, RGB (h, w, 3), the notice painted white."""
    import imageio.v3 as iio

    image = np.asarray(iio.imread(png), dtype=np.int64)[..., :3]
    area = image[:, : image.shape[1] - PANEL].copy()
    area[: NOTICE[0], : NOTICE[1]] = 255
    return area


def _robot_fraction(area: np.ndarray) -> float:
    """The share of pixels in the robot's light blue (blue well above red and green)."""
    r, g, b = area[..., 0], area[..., 1], area[..., 2]
    return float(((b - r > 30) & (b - g > 10)).mean())


@pytest.fixture(scope="module")
def run_log(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A run log of the tutorial's operation."""
    log = tmp_path_factory.mktemp("view") / "first.mcap"
    done = subprocess.run(
        r2op_command("-q", "run", "operations/first_reach.yaml", "--log", str(log)),
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    return log


def test_the_robot_is_drawn(run_log: Path, tmp_path: Path) -> None:
    browser = find_chromium()
    if browser is None:
        pytest.skip("no chromium on the PATH (.ci/run installs Debian's chromium)")
    pictures = {}
    for name, extra in (("shown", ()), ("hidden", ("--hide", "robot"))):
        command = r2op_command("view", str(run_log), "--no-browser", "--port", "0", *extra)
        with served(command, cwd=REPO) as url:
            pictures[name] = tmp_path / f"{name}.png"
            screenshot(url, pictures[name], browser=browser)
    pictures["blank"] = tmp_path / "blank.png"
    screenshot("about:blank", pictures["blank"], browser=browser, budget_ms=500)
    areas = {name: _view_pixels(png) for name, png in pictures.items()}
    assert areas["blank"].std() < 1.0  # a blank page is one colour
    assert areas["shown"].std() > 10.0 and areas["hidden"].std() > 10.0  # a scene is drawn
    shown, hidden = _robot_fraction(areas["shown"]), _robot_fraction(areas["hidden"])
    assert shown > 0.005, f"robot-coloured pixels: {shown:.4f} of the 3D area"
    assert shown > 10 * hidden, f"with the robot {shown:.4f}, without {hidden:.4f}"
