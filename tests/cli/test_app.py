"""The command line itself: explicit commands, a quick start, and the version."""

from __future__ import annotations

import subprocess
import sys

from typer.testing import CliRunner

from coconcepts.cli import COMMANDS, app
from coconcepts.cli.model import RELEVANCE_RULES, SETTING_NAMES
from coconcepts.concepts.relevance import METHODS
from coconcepts.concepts.settings import SETTINGS


def test_help_loads_no_numerical_library():
    # What makes --help quick, checked by what is imported rather than by a time (the time is
    # measured in benchmarks/bench_startup.py).
    code = (
        "import sys\n"
        "from coconcepts.cli import app\n"
        "try:\n    app(['--help'])\nexcept SystemExit:\n    pass\n"
        "heavy = [m for m in ('numpy', 'pandas', 'sklearn', 'scipy', 'matplotlib', 'librosa', 'numba') "
        "if m in sys.modules]\n"
        "print('HEAVY', heavy)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert "HEAVY []" in out


def test_every_command_is_registered_in_the_order_of_the_data():
    result = CliRunner().invoke(app, ["--help"], terminal_width=120)
    assert result.exit_code == 0
    lines = [line.strip("│ ").split(" ")[0] for line in result.output.splitlines()]
    positions = [lines.index(name) for name, _ in COMMANDS]
    assert positions == sorted(positions)


def test_the_help_names_every_relevance_rule():
    assert sorted(RELEVANCE_RULES.split(", ")) == sorted(METHODS)


def test_the_help_names_every_setting():
    assert SETTING_NAMES.split(", ") == list(SETTINGS)


def test_version():
    from importlib.metadata import version

    result = CliRunner().invoke(app, ["--version"])
    assert result.exit_code == 0 and result.output.strip() == f"coconcepts {version('coconcepts')}"
