"""How long compiling an operation takes (200 subtasks: under 100 ms for the compiler;
4,800 subtasks, of which 3,000 motions: under 2 s for ``r2op compile``).

The operation is the one ``benchmarks/validate.py`` generates (5 of every 8 subtasks are
motions). Three numbers, medians of R runs: the compiler alone (``compile_report`` on a
validated report: roots, sorts, ACM, options), the whole of ``compile_file`` in this process
(reading, validating and compiling), and ``r2op compile FILE -o OUT`` as a user runs it
(start-up and writing included; the command line tunes the garbage collector, which
``compile_file`` in a library caller does not).

Usage: ``python benchmarks/compile.py [--subtasks 200] [--repeat 9]``.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from validate import operation

from r2op.check.validate import validate_file
from r2op.compile.compiler import compile_file, compile_report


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
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "benchmark.yaml"
        path.write_text(operation(args.subtasks), encoding="utf-8")
        report = validate_file(path)
        assert not report.has_errors, report.diagnostics[:3]
        result = compile_report(report)
        assert result.compiled is not None, result.diagnostics[:3]
        compiler = _median_ms(lambda: compile_report(report), args.repeat)
        whole = _median_ms(lambda: compile_file(path), args.repeat)
        out = Path(folder) / "compiled.yaml"
        command = [sys.executable, "-m", "r2op.cli", "compile", str(path), "-o", str(out)]
        cli = _median_ms(
            lambda: subprocess.run(command, check=True, capture_output=True), args.repeat
        )
    motions = sum(1 for s in result.compiled.subtasks if s.kind == "motion")
    print(f"{args.subtasks} subtasks ({motions} motions), median of {args.repeat} runs")
    print(f"  compiler alone (compile_report):        {compiler:7.1f} ms")
    print(f"  read + validate + compile (compile_file): {whole:7.1f} ms")
    print(f"  r2op compile -o (a process, start-up included): {cli:7.1f} ms")


if __name__ == "__main__":
    main()
