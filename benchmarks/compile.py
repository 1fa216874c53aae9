"""How long compiling an operation takes (200 subtasks: under 100 ms for the compiler;
4,800 subtasks, of which 3,000 motions: under 2 s for ``r2op compile``).

The operation is the one ``benchmarks/validate.py`` generates (5 of every 8 subtasks are
motions). Medians of R runs:

* the compiler alone (``compile_report`` on a validated report: roots, sorts, ACM, options);
* the whole of ``compile_file`` in this process (reading, validating and compiling);
* the YAML text (``to_yaml``, r2op's writer), and the baseline in the same process: PyYAML's
  ``CSafeDumper`` with the same styles, which r2op used before (the two texts are checked
  to be equal); both with the command line's garbage-collector thresholds;
* ``r2op compile FILE -o OUT`` as a user runs it, YAML and JSON (start-up and writing
  included; the command line tunes the garbage collector, which ``compile_file`` in a
  library caller does not).

Usage: ``python benchmarks/compile.py [--subtasks 200] [--repeat 9] [--operation FILE]``.
"""

from __future__ import annotations

import argparse
import gc
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from typing import Any

import yaml
from validate import operation

from r2op.check.validate import validate_file
from r2op.cli import GC_THRESHOLDS
from r2op.compile.compiler import compile_file, compile_report
from r2op.compile.output import to_yaml


class _PyYAML(yaml.CSafeDumper):
    """The baseline: PyYAML's representer, libyaml's emitter, lists of scalars in flow
    style, no anchors."""

    def ignore_aliases(self, data: Any) -> bool:
        return True


def _represent_list(dumper: _PyYAML, data: list[Any]) -> yaml.Node:
    flow = all(not isinstance(item, dict | list) for item in data)
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flow)


_PyYAML.add_representer(list, _represent_list)


def _pyyaml(data: Any) -> str:
    header = "# compiled by r2op: ordered constraint stacks, solved level by level\n"
    body = yaml.dump(data, Dumper=_PyYAML, sort_keys=False, width=100, allow_unicode=True)
    return header + body


def _median_ms(call: object, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        call()  # type: ignore[operator]
        times.append((time.perf_counter() - start) * 1e3)
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--subtasks", type=int, default=200)
    parser.add_argument("--repeat", type=int, default=9)
    parser.add_argument(
        "--operation", type=Path, help="also write the generated operation here (to time by hand)"
    )
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "benchmark.yaml"
        text = operation(args.subtasks)
        path.write_text(text, encoding="utf-8")
        if args.operation is not None:
            args.operation.write_text(text, encoding="utf-8")
        report = validate_file(path)
        assert not report.has_errors, report.diagnostics[:3]
        result = compile_report(report)
        assert result.compiled is not None, result.diagnostics[:3]
        compiled = result.compiled
        defaults = gc.get_threshold()
        compiler = _median_ms(lambda: compile_report(report), args.repeat)
        whole = _median_ms(lambda: compile_file(path), args.repeat)
        gc.set_threshold(*GC_THRESHOLDS)  # the command line's, as when it writes the text
        ours = _median_ms(lambda: to_yaml(compiled), args.repeat)
        pyyaml = _median_ms(lambda: _pyyaml(compiled.to_data()), args.repeat)
        gc.set_threshold(*defaults)
        same = to_yaml(compiled) == _pyyaml(compiled.to_data())
        out = Path(folder) / "compiled.yaml"
        command = [sys.executable, "-m", "r2op.cli", "compile", str(path), "-o", str(out)]
        cli = _median_ms(
            lambda: subprocess.run(command, check=True, capture_output=True), args.repeat
        )
        json_command = [*command, "--format", "json"]
        cli_json = _median_ms(
            lambda: subprocess.run(json_command, check=True, capture_output=True), args.repeat
        )
    motions = sum(1 for s in compiled.subtasks if s.kind == "motion")
    print(f"{args.subtasks} subtasks ({motions} motions), median of {args.repeat} runs")
    print(f"  compiler alone (compile_report):          {compiler:7.1f} ms")
    print(f"  read + validate + compile (compile_file): {whole:7.1f} ms")
    print(f"  YAML text (to_yaml):                      {ours:7.1f} ms")
    print(f"  baseline, PyYAML's CSafeDumper:           {pyyaml:7.1f} ms", end="")
    print(f"  (ratio {ours / pyyaml:.2f}; same text: {'yes' if same else 'NO'})")
    print(f"  r2op compile -o (a process, start-up included), YAML: {cli:7.1f} ms")
    print(f"  the same, --format json:                              {cli_json:7.1f} ms")


if __name__ == "__main__":
    main()
