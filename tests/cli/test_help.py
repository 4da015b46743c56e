"""Every help screen reads as a user expects: no value type after a flag, paragraphs that fill 80 columns."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from coconcepts.cli import COMMANDS, app


@pytest.mark.parametrize("command", [[], *([name] for name, _ in COMMANDS)], ids=lambda c: " ".join(c) or "coconcepts")
def test_no_flag_shows_a_value_type(command):
    result = CliRunner().invoke(app, [*command, "--help"], terminal_width=120)
    assert result.exit_code == 0, result.output
    # Typer 0.29 wrote '--help <bool>', as if the flag took a value.
    assert "<bool>" not in result.output
    assert "--help" in result.output


@pytest.mark.parametrize("command", [[name] for name, _ in COMMANDS], ids=lambda c: c[0])
def test_the_help_reads_well_at_80_columns(command):
    # Each paragraph of the description fills its lines: none but its last is short (the
    # source's line breaks, kept, made "a full line, then two words" at 80 columns).
    result = CliRunner().invoke(app, [*command, "--help"], terminal_width=80)
    lines = result.output.splitlines()
    start = next(k for k, line in enumerate(lines) if "Usage:" in line) + 1
    prose = lines[start : next(k for k, line in enumerate(lines) if line.startswith("╭"))]
    paragraphs = "\n".join(line.strip() for line in prose).strip().split("\n\n")
    assert all(len(line) <= 80 for line in lines)
    for paragraph in paragraphs:
        short = [line for line in paragraph.splitlines()[:-1] if len(line) < 60]
        assert short == [], f"{command[0]} --help: ragged at 80 columns:\n{paragraph}"
