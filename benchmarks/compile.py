"""How long compiling a 200-subtask operation takes in process (budget: under 100 ms).

The operation is the one ``benchmarks/validate.py`` generates. Two numbers: the compiler alone
(``compile_report`` on a validated report: roots, sorts, ACM, options) and the whole of
``compile_file`` (reading, validating and compiling), medians of R runs.

Usage: ``python benchmarks/compile.py [--subtasks 200] [--repeat 9]``.
"""

from __future__ import annotations

import argparse
import statistics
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
    print(f"{args.subtasks} subtasks, median of {args.repeat} runs")
    print(f"  compiler alone (compile_report):        {compiler:7.1f} ms")
    print(f"  read + validate + compile (compile_file): {whole:7.1f} ms")


if __name__ == "__main__":
    main()
