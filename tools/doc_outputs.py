"""Re-run the commands whose output the docs show, and write what they print into the docs.

A block of a page in ``docs/`` (or the README) is generated when the line before its
```` ```console ```` fence is ``<!-- doc-output -->`` (or ``<!-- doc-output slow -->`` for one
that takes minutes). Its ``$ `` lines are the commands; everything else in it is their output,
rewritten by this script. A ```` ```pycon ```` block is a Python session: its ``>>> `` lines
(with their ``... `` continuations) run one after the other in one interpreter, and what each
prints or returns (its repr, as pprint lays it out at 100 columns) is written below it, as
the interactive interpreter shows it. The blocks of one page run in the page's order in one
empty folder (a later block may read what an earlier one wrote), as a reader would type them,
with::

    COLUMNS=200           so that rich's tables are as wide as the page shows them
    PYTHONUNBUFFERED=1    so that standard output and standard error interleave as on a terminal

Progress lines (``evaluating: 3/10 (6 s)``) are left out: they hold times. A command run in an
empty folder runs once per process (:data:`FIRST_RUNS`): what it printed and wrote depends on
the command alone, and several pages start with the same ``coconcepts demo --out demo``.

    python tools/doc_outputs.py            # rewrite every generated block
    python tools/doc_outputs.py --check    # exit 1, showing the differences, if a page is stale
    python tools/doc_outputs.py --quick    # only the blocks not marked slow (what the test runs)

``tests/test_doc_outputs.py`` runs the quick blocks and fails when a page and the commands
disagree.
"""

from __future__ import annotations

import argparse
import atexit
import difflib
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAGES = (ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")))
MARKER = re.compile(r"^<!-- doc-output( slow)? -->\n```(console|pycon)\n(.*?)^```\n", re.M | re.S)
#: A progress line of the command line when standard error is not a terminal (cli/_common.py).
PROGRESS = re.compile(r"^[\w' .,:()-]+: \d+(/\d+)? \(\d+ s\)$")
ENVIRONMENT = {"COLUMNS": "200", "PYTHONUNBUFFERED": "1"}
#: A command run in an empty folder: what it printed, and a copy of the folder it left.
FIRST_RUNS: dict[str, tuple[str, Path]] = {}


#: Runs a ``pycon`` block's statements (JSON on standard input) as the interactive interpreter
#: does, printing each after its prompts; an exception stops it with status 1.
SESSION = """
import code, json, pprint, sys, traceback
class Session(code.InteractiveInterpreter):
    def showtraceback(self):
        traceback.print_exc()
        sys.exit(1)
    showsyntaxerror = showtraceback
sys.displayhook = lambda value: value is None or pprint.pprint(value, width=100, sort_dicts=False)
session = Session()
for statement in json.load(sys.stdin):
    lines = statement.splitlines()
    print("".join(f"{'>>>' if k == 0 else '...'} {line}".rstrip() + "\\n" for k, line in enumerate(lines)), end="")
    sys.stdout.flush()
    if session.runsource(statement + "\\n", "<doc>", "single"):
        print(f"incomplete statement: {statement!r}", file=sys.stderr)
        sys.exit(1)
"""


@dataclass(frozen=True)
class Block:
    """A generated block of a page: where it lies, whether it is slow, its commands.

    A ``console`` block's commands are shell command lines; a ``pycon`` block's are Python
    statements (a statement of several lines is one command).
    """

    start: int
    end: int
    slow: bool
    commands: tuple[str, ...]
    language: str = "console"


def statements(code: str) -> tuple[str, ...]:
    """A ``pycon`` block's statements: each ``>>> `` line with the ``... `` lines after it."""
    found: list[list[str]] = []
    for line in code.splitlines():
        if line.startswith(">>> ") or line == ">>>":
            found.append([line[4:]])
        elif (line.startswith("... ") or line == "...") and found:
            found[-1].append(line[4:])
    return tuple("\n".join(lines) for lines in found)


def find_blocks(text: str) -> list[Block]:
    """The generated blocks of a page's text, in order."""
    found = []
    for match in MARKER.finditer(text):
        if match[2] == "pycon":
            commands = statements(match[3])
        else:
            commands = tuple(line[2:] for line in match[3].splitlines() if line.startswith("$ "))
        found.append(Block(match.start(3), match.end(3), bool(match[1]), commands, match[2]))
    return found


def environment() -> dict[str, str]:
    """The commands' environment: this one with :data:`ENVIRONMENT`, and this checkout's ``src``
    first on ``PYTHONPATH`` (a relative entry there would not reach it from the page's folder)."""
    paths = [str(ROOT / "src"), *(p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p)]
    return os.environ | ENVIRONMENT | {"PYTHONPATH": os.pathsep.join(paths)}


def run_command(command: str, folder: Path) -> str:
    """What ``command`` prints (standard output and error, in order), progress lines left out.

    A ``coconcepts`` command runs as ``python -m coconcepts`` of this interpreter with this
    checkout's ``src`` first on ``PYTHONPATH``, so that the checkout's code is what speaks. In
    an empty folder, a command run there before in this process is not run again: its output
    is given and the files it wrote are copied in (:data:`FIRST_RUNS`).
    """
    empty = not any(folder.iterdir())
    if empty and command in FIRST_RUNS:
        output, kept = FIRST_RUNS[command]
        shutil.copytree(kept, folder, dirs_exist_ok=True)
        return output
    output = _run_command(command, folder)
    if empty:
        kept = Path(tempfile.mkdtemp(prefix="coconcepts-doc-first-"))
        atexit.register(shutil.rmtree, kept, True)
        shutil.copytree(folder, kept, dirs_exist_ok=True)
        FIRST_RUNS[command] = (output, kept)
    return output


def _run_command(command: str, folder: Path) -> str:
    """:func:`run_command`, run."""
    words = shlex.split(command)
    if words[0] == "coconcepts":
        words = [sys.executable, "-m", "coconcepts", *words[1:]]
    done = subprocess.run(
        words, cwd=folder, env=environment(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True
    )
    if done.returncode:
        raise RuntimeError(f"$ {command} (in {folder}) failed with status {done.returncode}:\n{done.stdout}")
    lines = [line.rstrip() for line in done.stdout.splitlines() if not PROGRESS.match(line.strip())]
    return "".join(f"{line}\n" for line in lines)


def run_session(block: Block, folder: Path) -> str:
    """A ``pycon`` block's new text: each statement after its prompts, then what it gave."""
    done = subprocess.run(
        [sys.executable, "-c", SESSION], input=json.dumps(block.commands), cwd=folder, env=environment(),
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
    )
    if done.returncode:
        raise RuntimeError(f"a Python block (in {folder}) failed:\n{done.stdout}")
    return "".join(f"{line.rstrip()}\n" for line in done.stdout.splitlines())


def block_text(block: Block, folder: Path) -> str:
    """The block's new text: each command after ``$ ``, then what it printed."""
    if block.language == "pycon":
        return run_session(block, folder)
    return "".join(f"$ {command}\n{run_command(command, folder)}" for command in block.commands)


def regenerate(text: str, *, quick: bool = False) -> str:
    """The page's text with every generated block (every quick one with ``quick``) re-run.

    With ``quick``, the slow blocks keep their text and their commands are not run, so a quick
    block must not read what a slow one writes.
    """
    blocks = find_blocks(text)
    if not blocks:
        return text
    with tempfile.TemporaryDirectory(prefix="coconcepts-doc-") as folder:
        pieces, at = [], 0
        for block in blocks:
            pieces.append(text[at : block.start])
            pieces.append(text[block.start : block.end] if quick and block.slow else block_text(block, Path(folder)))
            at = block.end
        pieces.append(text[at:])
    return "".join(pieces)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--check", action="store_true", help="Write nothing; exit 1 if a page differs.")
    parser.add_argument("--quick", action="store_true", help="Only the blocks not marked slow.")
    args = parser.parse_args()
    stale = []
    for page in PAGES:
        text = page.read_text(encoding="utf-8")
        new = regenerate(text, quick=args.quick)
        if new == text:
            continue
        stale.append(page)
        if args.check:
            name = str(page.relative_to(ROOT))
            sys.stdout.writelines(difflib.unified_diff(text.splitlines(True), new.splitlines(True), name, name))
        else:
            temporary = page.with_name(f".{page.name}.tmp")
            temporary.write_text(new, encoding="utf-8")
            temporary.replace(page)
            print(f"rewrote {page.relative_to(ROOT)}")
    if args.check and stale:
        print(f"stale: {', '.join(str(p.relative_to(ROOT)) for p in stale)} (run python tools/doc_outputs.py)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
