"""The corpus through the real command line: output lines and exit codes.

Each ``tests/corpus/invalid/NAME.yaml`` has ``NAME.expected``: one ``line:col CODE`` per
diagnostic, in output order.
"""

from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

import pytest
from cli_helpers import r2op_command

from r2op.check.diagnostics import Severity
from r2op.check.rules import RULES

REPO = Path(__file__).resolve().parents[2]
CORPUS = REPO / "tests" / "corpus"
COMMAND = r2op_command("validate")
VALID = sorted((CORPUS / "valid").glob("*.yaml")) + sorted((REPO / "operations").glob("*.yaml"))
INVALID = sorted((CORPUS / "invalid").glob("*.yaml"))
WARNINGS = {r.code for r in RULES if r.severity is not Severity.ERROR}
LINE = re.compile(r"^(?P<file>[^:]+):(?P<line>\d+):(?P<col>\d+): (?P<sev>\w+)\[(?P<code>\w+)\] ")


def run(*args: str | Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [*COMMAND, *map(str, args)],
        cwd=REPO,
        capture_output=True,
        text=True,
        env={"PATH": "", "R2OP_RAISE_INTERNAL": "1"},
        timeout=60,
    )


def test_the_corpus_is_there() -> None:
    assert len(VALID) >= 2 and len(INVALID) >= 6
    assert all(p.with_suffix(".expected").is_file() for p in INVALID)


@pytest.mark.parametrize("path", VALID, ids=lambda p: f"{p.parent.name}-{p.stem}")
def test_valid(path: Path) -> None:
    done = run(path.relative_to(REPO), "--format", "concise", "--strict")
    assert (done.returncode, done.stdout, done.stderr) == (0, "", "")


@pytest.mark.parametrize("path", INVALID, ids=lambda p: p.stem)
def test_invalid(path: Path) -> None:
    relative = path.relative_to(REPO)
    done = run(relative, "--format", "concise")
    found = []
    for line in done.stdout.splitlines():
        match = LINE.match(line)
        assert match is not None, line
        assert match["file"] == str(relative)
        found.append(f"{match['line']}:{match['col']} {match['code']}")
    expected = path.with_suffix(".expected").read_text().split("\n")
    assert found == [e for e in expected if e]
    errors = any(f.split()[1] not in WARNINGS for f in found)
    assert done.returncode == (1 if errors else 0), done.stderr
    assert run(relative, "--format", "concise", "--strict").returncode == 1


def test_all_files_in_one_run_sorted_per_file() -> None:
    done = run(*(p.relative_to(REPO) for p in (*VALID, *INVALID)), "--format", "json")
    assert done.returncode == 1
    items = json.loads(done.stdout)
    files = [i["file"] for i in items]
    assert files == sorted(files, key=[str(p.relative_to(REPO)) for p in INVALID].index)
    assert {i["severity"] for i in items} == {"error", "warning"}


def test_github_format() -> None:
    done = run(CORPUS.relative_to(REPO) / "invalid" / "cyclic.yaml", "--format", "github")
    assert done.stdout.startswith("::error file=tests/corpus/invalid/cyclic.yaml,line=11,col=12,")
    assert done.returncode == 1


def test_usage_errors_exit_2() -> None:
    assert run("no/such/file.yaml").returncode == 2
    assert run(VALID[0], "--format", "xml").returncode == 2
    assert run().returncode == 2
