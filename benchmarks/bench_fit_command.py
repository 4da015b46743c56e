"""Where the time of ``coconcepts fit`` on CY101 goes: imports, reading, fitting, writing (issue 26).

Issue 26's cost goal: a single ``fit`` of the default setting on CY101 within 5 s on 2 cores.
This times, for each setting, the command itself (a fresh process, wall time) and its parts in
a second fresh process: the imports the command makes (``coconcepts.cli`` and what ``fit``
imports when it runs), ``read_table`` of the table, ``fit_table``, and ``save`` of the model,
one call each, as the command makes them (the read, since 24 December 2026, in a forked process
while the imports run, so that "read" is what is left of it after them; the search with every
core, as the command's ``--jobs`` default). With ``--before SRC`` (the ``src`` folder of an
older checkout, e.g. ``git archive``'d into a temporary folder) the older code is timed the
same way, the two sides taking turns (before, after, before, ...) so that a change of the
machine's load falls on both; the median of ``--rounds`` is printed, and whether both sides
read the same numbers (to the bit) and wrote the same model (the same JSON content).

The table is CY101 whole, made by ``coconcepts convert-cy101`` (docs/cy101.md) into a temporary
folder from ``--cy101 DIR``, or given as ``--table FILE``.

    python benchmarks/bench_fit_command.py --cy101 ../shared/data/cy101 [--before /tmp/old/src]
        [--settings axis-weights,paper,recommended,targeted] [--rounds 3]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

PARTS = ("command", "imports", "read", "fit", "write")

#: Timed in a fresh process: what ``coconcepts fit`` imports, then its three calls.
WORKER = r"""
import hashlib, inspect, json, sys, time
start = time.perf_counter()
import coconcepts.cli  # the command line, as the console script loads it
from coconcepts.data.table_io import read_table
try:  # since 24 December 2026 the command reads its table on another core while it imports
    from coconcepts.parallel import forked_call
except ImportError:
    forked_call = None
reading = forked_call(read_table, sys.argv[1]) if forked_call else None
try:  # what fit imports when it runs: since issue 26's default, the weights' search with it
    from coconcepts.evaluation.setting_fit import fit_setting
except ImportError:  # older code, whose fit fixed every setting's weights
    from coconcepts.concepts.colearner import fit_table
    fit_setting = None
imported = time.perf_counter()
table = reading.result() if reading else read_table(sys.argv[1])
read = time.perf_counter()
if fit_setting is None:
    model = fit_table(table, setting=sys.argv[2], random_state=0)
else:  # with every core where the search takes n_jobs, as the command's --jobs default
    jobs = {"n_jobs": -1} if "n_jobs" in inspect.signature(fit_setting).parameters else {}
    model = fit_setting(table, setting=sys.argv[2], random_state=0, **jobs).model
fitted = time.perf_counter()
model.save(sys.argv[3])
written = time.perf_counter()
print(json.dumps({
    "imports": imported - start, "read": read - imported, "fit": fitted - read, "write": written - fitted,
    "features": hashlib.sha256(table.features.to_numpy().tobytes()).hexdigest(),
}))
"""


def run_side(side: str, src: str, table: Path, setting: str, folder: Path) -> dict:
    """One command and one timing of the parts, with the code of ``src``."""
    env = os.environ | {"PYTHONPATH": src}
    model = folder / f"model-{setting}-{side}.json"
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "coconcepts", "fit", str(table), "-o", str(model), "--setting", setting],
                   env=env, check=True, capture_output=True)
    command = time.perf_counter() - start
    done = subprocess.run([sys.executable, "-c", WORKER, str(table), setting, str(model)],
                          env=env, check=True, capture_output=True, text=True)
    parts = json.loads(done.stdout.splitlines()[-1])
    return parts | {"command": command, "model": model, "bytes": model.stat().st_size}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--cy101", type=Path, help="the CY101 folder convert-cy101 reads")
    source.add_argument("--table", type=Path, help="a feature table already made")
    parser.add_argument("--before", help="the src folder of the older code")
    parser.add_argument("--settings", default="axis-weights,paper,recommended,targeted")
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    from _machine import header

    header("coconcepts fit on CY101: the command and its parts")
    after = str(Path(__file__).resolve().parents[1] / "src")
    sides = {"before": args.before, "after": after} if args.before else {"after": after}
    with tempfile.TemporaryDirectory(prefix="coconcepts-fit-") as temporary:
        folder = Path(temporary)
        table = args.table
        if table is None:
            table = folder / "cy101_objects.csv"
            subprocess.run([sys.executable, "-m", "coconcepts", "convert-cy101", str(args.cy101), "-o", str(table)],
                           env=os.environ | {"PYTHONPATH": after}, check=True, capture_output=True)
        print(f"table: {table.name}, {table.stat().st_size:,} bytes; rounds: {args.rounds}, sides taking turns")
        print()
        print("| setting | side | " + " | ".join(f"{part} [s]" for part in PARTS) + " | model file [MB] |")
        print("|---|---|" + "---:|" * (len(PARTS) + 1))
        for setting in args.settings.split(","):
            runs: dict[str, list[dict]] = {side: [] for side in sides}
            for _ in range(args.rounds):
                for side, src in sides.items():
                    runs[side].append(run_side(side, src, table, setting, folder))
            for side, done in runs.items():
                medians = [statistics.median(run[part] for run in done) for part in PARTS]
                cells = " | ".join(f"{value:.2f}" for value in medians)
                print(f"| {setting} | {side} | {cells} | {done[-1]['bytes'] / 1e6:.1f} |", flush=True)
            if len(sides) == 2:
                old, new = (runs[side][-1] for side in sides)
                same_numbers = old["features"] == new["features"]
                same_model = json.loads(old["model"].read_text()) == json.loads(new["model"].read_text())
                print(f"| {setting} | same numbers read: {same_numbers}; same model written: {same_model} |",
                      flush=True)
    print()
    print("load average at the end: " + ", ".join(f"{load:.2f}" for load in os.getloadavg()))


if __name__ == "__main__":
    main()
