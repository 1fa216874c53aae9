"""``robot import`` reads its URDF once, and gets from that reading what the written URDF
says (continuous joints made revolute)."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import pytest

from r2op.robot.importer import import_robot
from r2op.robot.urdf import read_urdf
from tests.unit.robot.test_importer import sources  # noqa: F401 (a fixture)


def test_the_urdf_is_parsed_once(
    sources: tuple[Path, Path, Path],  # noqa: F811
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    urdf, srdf, packages = sources
    parse = ET.parse
    parsed: list[str] = []

    def counted(source: str | Path, *args: Any) -> Any:
        parsed.append(str(source))
        return parse(source, *args)

    monkeypatch.setattr(ET, "parse", counted)
    out = tmp_path / "arm2"
    report = import_robot(urdf, srdf, out, package_dirs=[packages])
    assert parsed.count(str(urdf)) == 1
    assert not any(p.endswith(".urdf") and p != str(urdf) for p in parsed)
    monkeypatch.setattr(ET, "parse", parse)
    written = read_urdf(out / "arm2.urdf")
    elbow = next(j for j in written.joints if j.name == "elbow")
    assert (elbow.lower, elbow.upper) == (-math.pi, math.pi)
    assert report.poses and report.groups
