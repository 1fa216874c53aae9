"""Negative, NaN and empty tolerances and sizes: the models refuse them (S004), located."""

from __future__ import annotations

from collections.abc import Callable

import pytest

Found = list[tuple[int, int, str]]

OP = """\
version: 1
name: sizes
robot: r2c6
subtasks:
  - name: a
    goal:
      - {{frame: r2/left_palm, target: {{xyz: [0.3, 0.3, 0.3]}}, {volume}}}
"""


@pytest.mark.parametrize(
    ("volume", "bad"),
    [
        ("position: {sphere: -0.01}", "-0.01"),
        ("position: {sphere: .nan}", ".nan"),
        ("position: {sphere: 0}", "0}"),
        ("position: {box: [0.1, -0.1, 0.1]}", "-0.1"),
        ("position: {box: [0.1, 0.1, 0]}", "0]"),
        ("position: {cylinder: {radius: 0.1, length: .nan}}", ".nan"),
        ("orientation: {tolerance: -0.1}", "-0.1"),
        ("orientation: {tolerance: [0.1, .nan, 0.1]}", ".nan"),
        ("orientation: {tolerance_deg: -3}", "-3"),
    ],
)
def test_bad_size_is_located(volume: str, bad: str, found: Callable[..., Found]) -> None:
    text = OP.format(volume=volume)
    line = text.splitlines()[6]
    column = line.index(bad, line.index(volume.split(":")[0])) + 1
    assert found(text) == [(7, column, "S004")]


def test_fine_sizes_pass(found: Callable[..., Found]) -> None:
    assert found(OP.format(volume="position: {sphere: 0.01}, orientation: {tolerance: .inf}")) == []


def test_empty_joint_goal_and_no_goal(found: Callable[..., Found]) -> None:
    text = "version: 1\nname: e\nrobot: r2c6\nsubtasks:\n  - {name: a, goal: {joints: {}}}\n"
    assert [code for _, _, code in found(text)] == ["S004"]
    text = "version: 1\nname: e\nrobot: r2c6\nsubtasks:\n  - {name: a}\n"
    assert [code for _, _, code in found(text)] == ["S004"]
