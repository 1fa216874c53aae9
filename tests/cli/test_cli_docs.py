"""docs/cli.md documents every command and every exit code the CLI has."""

from __future__ import annotations

from pathlib import Path

import typer.main

from r2op.cli import app
from r2op.codes import ExitCode

PAGE = Path(__file__).resolve().parents[2] / "docs" / "cli.md"


def _commands(group: typer.Typer, prefix: str = "") -> list[str]:
    names = [f"{prefix}{c.name or c.callback.__name__}" for c in group.registered_commands]  # type: ignore[union-attr]
    for sub in group.registered_groups:
        assert sub.typer_instance is not None
        names += _commands(sub.typer_instance, f"{prefix}{sub.name} ")
    return names


def test_every_command_has_a_section() -> None:
    text = PAGE.read_text(encoding="utf-8")
    for command in _commands(app):
        assert f"`r2op {command.rstrip('_')}" in text, command


def test_every_exit_code_is_in_the_table() -> None:
    text = PAGE.read_text(encoding="utf-8")
    for code in ExitCode:
        assert f"| {int(code)} |" in text, code


def test_the_app_builds() -> None:
    assert typer.main.get_command(app).name == "r2op"
