"""A scene file gets the unit-slip checks of an operation: the rules that read only the YAML
as written, each once."""

from __future__ import annotations

from pathlib import Path

from r2op import codes
from r2op.check.rules import RULES
from r2op.check.validate import validate_file

SCENE = """\
version: 1
objects:
  bar:
    pose: {xyz: [0, 0, 0], rpy: [180, 0, 0]}
"""


def test_the_unit_rules_are_the_source_checks() -> None:
    units = [r.code for r in RULES if r.source_check is not None]
    assert units == [codes.TOLERANCE_IN_DEGREES, codes.RPY_IN_DEGREES, codes.BELOW_RESOLUTION]


def test_a_scene_file_gets_the_unit_slips(tmp_path: Path) -> None:
    scene = tmp_path / "scene.yaml"
    scene.write_text(SCENE)
    report = validate_file(scene)
    assert report.load.kind == "scene"
    assert [d.code for d in report.diagnostics] == [codes.RPY_IN_DEGREES]
