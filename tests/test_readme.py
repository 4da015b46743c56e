"""The README as a script: its command blocks, in order, in an empty folder, all succeed.

A newcomer copies the README's ``bash`` blocks one after the other; so does this test, and it
runs the ``python`` blocks too, one after the other in one namespace (as pasted into one
session), each after the commands above it. What it changes, and why (nothing else):

- ``pip install ...`` is not run: the package under test is the one installed.
- The block of the tests themselves (``ruff check .``, ``python -m pytest``) is not run: it is
  this suite.
- ``coconcepts reproduce`` gets ``--corruption-seeds 2 --sweep-points 3 --jobs 1`` and, on the
  simulated world, ``--seeds 1``: the main job whole, with fewer repeats of Fig. 5b, fewer
  weights in Figs. 5a and 5b and one world, not five (its numbers at the defaults and its
  further worlds are tested in ``tests/experiments``; here, that it runs), in this process (its
  two workers would cost 4 CPU seconds of start-up beside the suite's own workers; that the
  numbers do not depend on the workers is tested there too). That run is the session's
  (``reproduced`` of tests/conftest.py, with the same flags): its folder is copied in, not made
  a second time, and the tests of the report read the same run.
- ``coconcepts evaluate --folds K`` runs with at most 2 folds and ``--inner-repeats 1``: the
  same command, a fraction of the work of 10 folds of 5 inner repeats (what the folds and the
  repeats give is tested in ``tests/evaluation``).
- ``coconcepts serve`` gets ``--port`` of a free port; it runs in its own process until its
  page answers, then gets Ctrl-C, as the README says.
- ``coconcepts play`` and ``coconcepts ask`` read their answers from a script: ``quit``.
- A command that names CY101 (``cy101`` in an argument) runs in the second test, which is
  skipped when CY101 is absent from ``../shared/data/cy101`` (beside the repository, where
  the README's commands find it). There the README's path becomes a copy of CY101 with every
  trial of the objects of half its nouns (10 of 20, every other one: 50 objects, 5 of its axes
  keep enough objects per pole) and the features of two modalities only (optical flow and the
  fingers: 96 of 4318), and ``reproduce --data`` gets ``--folds 2``, so that CY101's commands
  take half a minute, not half an hour (CY101 whole is tested in ``tests/data/test_cy101.py``).

Both tests are marked ``slow``: the quick subset (``pytest -m "not slow"``) leaves them out.
"""

from __future__ import annotations

import json
import re
import shlex
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pandas as pd
import pytest
from typer.testing import CliRunner

from coconcepts.cli import app

from .conftest import SMALL_REPRODUCE

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
CY101 = ROOT.parent / "shared" / "data" / "cy101"
CY101_IN_README = "cy101/"
#: Flags added to ``reproduce`` (see the module's docstring).
QUICK_REPRODUCE = ["--corruption-seeds", "2", "--sweep-points", "3", "--jobs", "1"]
#: Added to a ``reproduce`` of the simulated world (see the module's docstring).
QUICK_REPRODUCE_WORLD = ["--seeds", "1"]
#: The most folds an ``evaluate`` of the README runs with here (see the module's docstring).
MOST_FOLDS = 2
#: Added to an ``evaluate`` with ``--folds`` (see the module's docstring).
QUICK_EVALUATE = ["--inner-repeats", "1"]
#: Added to a ``reproduce --data`` (see the module's docstring).
QUICK_REPRODUCE_DATA = ["--folds", "2"]
#: The modalities of the smaller CY101 (see the module's docstring): 96 of its 4318 features.
CY101_MODALITIES = ("flow", "fingers")
#: Every how many of CY101's nouns the smaller copy keeps (see the module's docstring).
CY101_NOUN_STEP = 2


def blocks(text: str) -> list[tuple[str, str]]:
    """The README's fenced ``bash`` and ``python`` blocks, in order, as (language, code)."""
    return [(m[1], m[2]) for m in re.finditer(r"^```(bash|python)\n(.*?)^```", text, re.S | re.M)]


def commands(code: str) -> list[list[str]]:
    """The commands of a bash block: each line split as the shell would, ``&&`` chains apart."""
    found = []
    for line in code.splitlines():
        words = shlex.split(line, comments=True)
        while words:
            cut = words.index("&&") if "&&" in words else len(words)
            found.append(words[:cut])
            words = words[cut + 1 :]
    return found


def steps(text: str) -> list[tuple[str, object]]:
    """The README's steps in order: ('command', argv) and ('python', code)."""
    found: list[tuple[str, object]] = []
    for language, code in blocks(text):
        if language == "python":
            found.append(("python", code))
            continue
        for argv in commands(code):
            if argv[:2] == ["pip", "install"]:
                continue
            if argv[:2] == ["ruff", "check"] or argv[:3] == ["python", "-m", "pytest"]:
                continue
            assert argv[0] == "coconcepts", f"the README runs {' '.join(argv)!r}, which this test does not know"
            found.append(("command", argv))
    return found


def needs_cy101(step: tuple[str, object]) -> bool:
    kind, body = step
    words = body if kind == "command" else [body]
    return any("cy101" in word.lower() for word in words)


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def _serve(argv: list[str], folder: Path) -> None:
    """Start ``coconcepts serve``, wait for its page, stop it with Ctrl-C."""
    port = _free_port()
    process = subprocess.Popen(
        [sys.executable, "-m", "coconcepts", *argv[1:], "--port", str(port)],
        cwd=folder,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    try:
        deadline, status = time.monotonic() + 120, None
        while time.monotonic() < deadline and process.poll() is None and status is None:
            try:
                with urllib.request.urlopen(f"http://127.0.0.1:{port}/", timeout=5) as page:
                    status = page.status
            except OSError:
                time.sleep(0.5)
    finally:
        process.send_signal(2)  # Ctrl-C, as the README says
        output = process.communicate(timeout=60)[0]
    assert status == 200, f"{' '.join(argv)}: the page did not answer\n{output}"


def run_steps(chosen: list[tuple[str, object]], folder: Path, monkeypatch, ran: dict | None = None) -> dict:
    """Run the steps in ``folder``; a failure of a command of :data:`KNOWN_TO_FAIL` is an xfail at the end.

    ``ran`` maps a command (its words after ``coconcepts``, flags added, as a tuple) that the
    session has run already, with the same ``--out`` name, to the folder it wrote: that folder is
    copied in place of running the command again. Returns each command's result (its line as
    the README shows it: the result of Click's runner; none for a copied run).
    """
    monkeypatch.chdir(folder)
    known = []
    results = {}
    namespace: dict = {}
    runner = CliRunner()
    for kind, body in chosen:
        if kind == "python":
            exec(compile(body, "README.md (a python block)", "exec"), namespace)
            continue
        argv = [CY101_IN_README_COPY.get(word, word) for word in body]
        if argv[1] == "serve":
            _serve(argv, folder)
            continue
        if argv[1] == "reproduce":
            argv = [*argv, *QUICK_REPRODUCE, *(QUICK_REPRODUCE_DATA if "--data" in argv else QUICK_REPRODUCE_WORLD)]
        if argv[1] == "evaluate" and "--folds" in argv[:-1]:
            at = argv.index("--folds") + 1
            if argv[at].isdigit() and int(argv[at]) > MOST_FOLDS:
                argv[at] = str(MOST_FOLDS)
            argv = [*argv, *QUICK_EVALUATE]
        if tuple(argv[1:]) in (ran or {}):
            shutil.copytree(ran[tuple(argv[1:])], folder / argv[argv.index("--out") + 1])
            continue
        answers = "quit\n" if argv[1] in ("play", "ask") else None
        result = runner.invoke(app, argv[1:], input=answers, env={"COLUMNS": "160"})
        shown = " ".join(body)
        if shown in KNOWN_TO_FAIL:
            assert result.exit_code != 0, f"$ {shown} works now: take it out of KNOWN_TO_FAIL"
            known.append(f"$ {shown}: {KNOWN_TO_FAIL[shown]}")
            continue
        assert result.exit_code == 0, f"$ {shown}\n{result.output}\n{result.exception!r}"
        results[shown] = result
    if known:
        pytest.xfail("; ".join(known))
    return results


#: The README's path of CY101, and the folder the test gives instead (set by the CY101 test).
CY101_IN_README_COPY: dict[str, str] = {}

#: Commands of the README known to fail, and why: each is run and must still fail (once it
#: works, take it out), the steps after it run all the same, and the test is then marked as an
#: expected failure naming them. Keep this empty but for a section being rewritten.
KNOWN_TO_FAIL: dict[str, str] = {}


#: The README's main job as this test runs it (:data:`QUICK_REPRODUCE` and
#: :data:`QUICK_REPRODUCE_WORLD` added): the session's run, copied in (a README that names
#: another ``--out`` or a test with other flags runs its own).
SESSION_REPRODUCE = ("reproduce", "--out", "report", *SMALL_REPRODUCE)


@pytest.mark.slow
@pytest.mark.xdist_group("small_reproduce")  # the worker that runs the session's reproduce (tests/conftest.py)
def test_the_readme_runs_as_a_script(tmp_path, monkeypatch, reproduced):
    chosen = [step for step in steps(README.read_text(encoding="utf-8")) if not needs_cy101(step)]
    names = [body[1] for kind, body in chosen if kind == "command"]
    # The walk-through is there (so that a README that lost its blocks does not pass quietly).
    assert {"reproduce", "simulate", "extract", "split", "fit", "show", "predict", "evaluate", "guess"} <= set(names)
    assert {"play", "ask", "serve"} <= set(names)
    printed = run_steps(chosen, tmp_path, monkeypatch, ran={SESSION_REPRODUCE: reproduced})
    assert (tmp_path / "report" / "report.md").exists() and (tmp_path / "model.json").exists()
    _the_walkthrough_prints_the_reports_numbers(tmp_path, printed)


def _accuracy_row(output: str) -> list[float]:
    """The shares of ``predict``'s accuracy row: nouns, each axis, then the adjectives."""
    (row,) = [line for line in output.splitlines() if "test rows" in line]
    return [int(right) / int(total) for right, total in re.findall(r"\d+% \((\d+)/(\d+)\)", row)]


def _the_walkthrough_prints_the_reports_numbers(folder: Path, printed: dict) -> None:
    """The README's walk-through (simulate -> extract -> split -> fit -> predict, seed 0) makes
    the features, the model and the s_perc / s_comb accuracies of the README's ``reproduce``
    (seed 0), and ``evaluate LEARN --test TEST`` says why its co-learner rows differ (issue 25,
    item 4): checked on the README's own run, not on a second one."""
    results = json.loads((folder / "report" / "results.json").read_text())
    assert results["settings"]["seed"] == 0
    report = (folder / "report" / "report.md").read_text()
    assert "`fit --setting paper --seed 0` and `predict` make this run's features" in report
    # One seed rule: the same world and features as the main job's, byte for byte.
    assert (folder / "features.csv").read_bytes() == (folder / "report" / "features.csv").read_bytes()
    # The README's model.json is another setting's by now (its last steps): fitted again, as then.
    runner = CliRunner()
    assert runner.invoke(app, ["fit", "learn.csv", "-o", "walkthrough.json", "--setting", "paper"]).exit_code == 0
    perceptual = runner.invoke(app, ["predict", "walkthrough.json", "test.csv", "--perceptual"], env={"COLUMNS": "200"})
    assert perceptual.exit_code == 0, perceptual.output
    axes = results["settings"]["axes"]
    combined = printed["coconcepts predict model.json test.csv"].stdout
    for output, row in ((combined, "s_comb"), (perceptual.stdout, "s_perc")):
        shares, expected = _accuracy_row(output), results["test_accuracy"][row]
        assert shares[0] == pytest.approx(expected["nouns"]), row
        for axis, share in zip(axes, shares[1:-1], strict=True):
            assert share == pytest.approx(expected["adjectives"][axis]), (row, axis)
        assert shares[-1] == pytest.approx(expected["adjectives"]["overall"]), row
    said = " ".join(printed["coconcepts evaluate learn.csv --test test.csv"].stderr.split())
    assert "fit theirs with 0 itself" in said and "the SVM row is seeded as the report's SVM" in said


def _smaller_cy101(folder: Path) -> Path:
    """CY101 with every :data:`CY101_NOUN_STEP`-th noun's objects and the features of
    :data:`CY101_MODALITIES` only, in its own three files."""
    folder.mkdir()
    blocks = pd.read_csv(CY101 / "cy101_feature_blocks.csv")
    blocks = blocks[blocks["modality"].isin(CY101_MODALITIES)]
    blocks.to_csv(folder / "cy101_feature_blocks.csv", index=False)
    trials = pd.read_csv(CY101 / "cy101_trials.csv")
    trials = trials[trials["category"].isin(list(dict.fromkeys(trials["category"]))[::CY101_NOUN_STEP])]
    features = [c for c in trials.columns if c.count("__") == 2 and not c.startswith(("noun_", "adj_"))]
    kept = {c for c in features if c.split("__")[1] in CY101_MODALITIES}
    trials.drop(columns=[c for c in features if c not in kept]).to_csv(folder / "cy101_trials.csv", index=False)
    properties = CY101 / "cy101_mosaic_properties_partial.csv"
    (folder / properties.name).write_bytes(properties.read_bytes())
    return folder


@pytest.mark.slow
@pytest.mark.skipif(not (CY101 / "cy101_trials.csv").exists(), reason=f"CY101 is not at {CY101} (docs/cy101.md)")
def test_the_readme_cy101_commands_run_in_order(tmp_path, monkeypatch):
    chosen = [step for step in steps(README.read_text(encoding="utf-8")) if needs_cy101(step)]
    assert any(kind == "command" and CY101_IN_README in body for kind, body in chosen)
    smaller = _smaller_cy101(tmp_path / "cy101_data")
    monkeypatch.setitem(CY101_IN_README_COPY, CY101_IN_README, str(smaller))
    (tmp_path / "run").mkdir()
    run_steps(chosen, tmp_path / "run", monkeypatch)


def test_every_command_known_to_fail_is_still_in_the_readme():
    shown = {" ".join(body) for kind, body in steps(README.read_text(encoding="utf-8")) if kind == "command"}
    gone = [command for command in KNOWN_TO_FAIL if command not in shown]
    assert gone == [], f"no longer in the README, take them out of KNOWN_TO_FAIL: {gone}"
