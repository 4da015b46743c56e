"""The main job's time, one code against another: ``coconcepts reproduce`` in turns, wall and CPU.

Run ``python benchmarks/bench_main_job.py --before /tmp/old/src --rounds 3 [--args "--sensors kinect"]``:
each round runs ``coconcepts reproduce --out <tmp> --jobs 2`` once with ``PYTHONPATH=<before>``
(an exported older checkout's ``src``) and once with this checkout's ``src``, taking turns so
that a shared machine's load falls on both alike; it prints the wall time and the CPU time of
the command and its workers (``resource.getrusage(RUSAGE_CHILDREN)``) of every run, and the
medians. Issue 25's bound: the main job within 2x its time before.
"""

from __future__ import annotations

import argparse
import os
import resource
import shlex
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import header

HERE = Path(__file__).resolve().parents[1] / "src"


def _run(src: str, extra: list[str]) -> tuple[float, float]:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    with tempfile.TemporaryDirectory() as folder:
        env = os.environ | {"PYTHONPATH": src}
        command = [sys.executable, "-m", "coconcepts", "reproduce", "--out", f"{folder}/report", "--jobs", "2", *extra]
        subprocess.run(command, env=env, check=True, capture_output=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--before", required=True, help="the older code's src folder")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--args", default="", help="extra arguments of reproduce, for both")
    args = parser.parse_args()
    header("the main job, before and after")
    extra = shlex.split(args.args)
    times: dict[str, list[tuple[float, float]]] = {"before": [], "after": []}
    for round_ in range(args.rounds):
        for name, src in (("before", args.before), ("after", str(HERE))):
            wall, cpu = _run(src, extra)
            times[name].append((wall, cpu))
            load = os.getloadavg()[0]
            print(f"round {round_ + 1} {name}: wall {wall:.1f} s, CPU {cpu:.1f} s, load {load:.1f}", flush=True)
    print("\n| code | wall, median [s] | CPU, median [s] |")
    print("|---|---:|---:|")
    for name, runs in times.items():
        print(f"| {name} | {np.median([w for w, _ in runs]):.1f} | {np.median([c for _, c in runs]):.1f} |")
    ratio = np.median([c for _, c in times["after"]]) / np.median([c for _, c in times["before"]])
    print(f"\nafter / before, CPU: {ratio:.2f}")


if __name__ == "__main__":
    main()
