"""Pictures of a running view, as a person would see it: a headless Chromium screenshot.

WebGL runs on the CPU (SwiftShader), so no GPU or display is needed. Chromium's virtual
time lets the page load, connect to the view's server and draw before the picture is
taken; the run is bounded by a timeout. Used by the screenshot test
(``tests/e2e/test_view_screenshot.py``) and for the tutorial's picture
(``benchmarks/view.py --screenshot``).
"""

from __future__ import annotations

import queue
import re
import shutil
import subprocess
import tempfile
import threading
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path

BROWSERS = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")
"""Executables tried, in order (Debian's package is ``chromium``)."""


_URL = re.compile(r"r2op view: (http://\S+)")


@contextmanager
def served(
    command: Sequence[str], cwd: Path | None = None, timeout: float = 300.0
) -> Iterator[str]:
    """Run ``command`` (an ``r2op view ... --no-browser`` command line) and yield the URL it
    prints once it serves; the process is always ended (SIGTERM, then SIGKILL).

    Raises:
        RuntimeError: it exited, or printed no URL within ``timeout`` [s]; with its output.
    """
    process = subprocess.Popen(
        list(command),
        cwd=cwd,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    lines: queue.Queue[str | None] = queue.Queue()

    def read() -> None:
        assert process.stdout is not None
        for line in process.stdout:
            lines.put(line)
        lines.put(None)

    threading.Thread(target=read, daemon=True).start()
    try:
        seen: list[str] = []
        while True:
            try:
                line = lines.get(timeout=timeout)
            except queue.Empty:
                raise RuntimeError(f"no URL after {timeout} s: {''.join(seen)}") from None
            if line is None:
                raise RuntimeError(f"r2op view exited ({process.wait()}): {''.join(seen)}")
            seen.append(line)
            match = _URL.search(line)
            if match is not None:
                break
        yield match.group(1)
    finally:
        process.terminate()
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


def find_chromium() -> str | None:
    """The first of :data:`BROWSERS` on the ``PATH``, or ``None``."""
    return next((found for name in BROWSERS if (found := shutil.which(name))), None)


def screenshot(
    url: str,
    out: Path,
    *,
    browser: str,
    size: tuple[int, int] = (1280, 800),
    budget_ms: int = 8000,
    timeout: float = 180.0,
) -> None:
    """Save a PNG of ``url`` at ``size`` (width, height [px]) to ``out``, taken after
    ``budget_ms`` of the page's virtual time.

    Raises:
        subprocess.CalledProcessError: the browser failed (its output is in the error).
        subprocess.TimeoutExpired: it took longer than ``timeout`` [s].
    """
    with tempfile.TemporaryDirectory(prefix="r2op-chromium-") as profile:
        command = [
            browser,
            "--headless",
            "--no-sandbox",  # as root (CI), Chromium refuses to start sandboxed
            "--use-angle=swiftshader",
            "--enable-unsafe-swiftshader",
            "--hide-scrollbars",
            "--no-first-run",
            f"--user-data-dir={profile}",
            f"--window-size={size[0]},{size[1]}",
            f"--virtual-time-budget={budget_ms}",
            f"--screenshot={out}",
            url,
        ]
        subprocess.run(command, check=True, capture_output=True, timeout=timeout)
