"""How quickly the command line starts and answers: ``--help``, and the one-shot commands.

Each command runs in a fresh process, ``--repeats`` times, the cases interleaved (one run of
each case in turn, so that a change of the machine's load falls on all of them alike), beside
two yardsticks: ``python -c "import numpy"`` (issue 12: ``--help`` within 4x its time) and
``python -c "import numpy, pandas"`` (issue 27: ``coconcepts guess MODEL hard round`` within 3x
its time). The answering commands (``guess``, ``show``, ``predict``) read the model and the
test table of ``coconcepts demo``, made first in a temporary folder. The median of the wall
times is printed, with the ratio to each yardstick, and the list of heavy modules each
answering command imported (``python -X importtime``).

    python benchmarks/bench_startup.py [--repeats 11]
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _machine import header

COCONCEPTS = [sys.executable, "-m", "coconcepts"]
NUMPY = 'python -c "import numpy"'
NUMPY_PANDAS = 'python -c "import numpy, pandas"'
#: What a one-shot answer should not need (issue 27).
HEAVY = ("sklearn", "scipy.stats")


def cases(folder: Path) -> dict[str, list[str]]:
    model, test = str(folder / "model.json"), str(folder / "test.csv")
    return {
        NUMPY: [sys.executable, "-c", "import numpy"],
        NUMPY_PANDAS: [sys.executable, "-c", "import numpy, pandas"],
        'python -c "import sklearn.base"': [sys.executable, "-c", "import sklearn.base"],
        "coconcepts --help": [*COCONCEPTS, "--help"],
        "coconcepts fit --help": [*COCONCEPTS, "fit", "--help"],
        "coconcepts --version": [*COCONCEPTS, "--version"],
        "coconcepts guess MODEL hard round": [*COCONCEPTS, "guess", model, "hard", "round"],
        "coconcepts show MODEL": [*COCONCEPTS, "show", model],
        "coconcepts predict MODEL TEST": [*COCONCEPTS, "predict", model, test],
    }


def run_once(command: list[str]) -> float:
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def heavy_imports(command: list[str]) -> list[str]:
    """The modules of :data:`HEAVY` that ``command`` imports (``python -X importtime``)."""
    done = subprocess.run([sys.executable, "-X", "importtime", *command[1:]], capture_output=True, text=True)
    names = {line.rsplit("|", 1)[-1].strip() for line in done.stderr.splitlines() if line.startswith("import time:")}
    return [name for name in HEAVY if name in names]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=11)
    args = parser.parse_args()
    header("command-line start-up and one-shot answers")
    if shutil.which("coconcepts") is None:
        print("(the coconcepts script is not on PATH; timing python -m coconcepts)")
    with tempfile.TemporaryDirectory(prefix="coconcepts-startup-") as temporary:
        folder = Path(temporary) / "demo"
        subprocess.run([*COCONCEPTS, "demo", "--out", str(folder)], check=True, capture_output=True)
        commands = cases(folder)
        times: dict[str, list[float]] = {name: [] for name in commands}
        for _ in range(args.repeats):
            for name, command in commands.items():
                times[name].append(run_once(command))
        heavy = {name: heavy_imports(command) for name, command in commands.items() if name.startswith("coconcepts")}
    medians = {name: statistics.median(values) for name, values in times.items()}
    print(f"| command | median of {args.repeats} [s] | x import numpy | x import numpy, pandas "
          "| imports sklearn, scipy.stats |")
    print("|---|---:|---:|---:|---|")
    for name, seconds in medians.items():
        imported = ", ".join(heavy[name]) if heavy.get(name) else ("neither" if name in heavy else "")
        print(f"| `{name}` | {seconds:.3f} | {seconds / medians[NUMPY]:.2f} | {seconds / medians[NUMPY_PANDAS]:.2f} "
              f"| {imported} |")


if __name__ == "__main__":
    main()
