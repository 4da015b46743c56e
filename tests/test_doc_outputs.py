"""The command outputs the docs show are what the commands print today (tools/doc_outputs.py).

The quick blocks are re-run and compared with the pages; the slow ones (marked ``slow``, a
5-fold ``evaluate`` of minutes) keep their text here and are re-run by the tool itself. When
this fails, run ``python tools/doc_outputs.py`` and read the pages' prose around the new
numbers.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _tool():
    spec = importlib.util.spec_from_file_location("doc_outputs", ROOT / "tools" / "doc_outputs.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # its dataclass looks its module up there
    spec.loader.exec_module(module)
    return module


doc_outputs = _tool()
GENERATED = [page for page in doc_outputs.PAGES if doc_outputs.find_blocks(page.read_text(encoding="utf-8"))]


def test_the_pages_with_command_outputs_mark_them():
    names = {page.name for page in GENERATED}
    assert "evaluate.md" in names
    blocks = doc_outputs.find_blocks((ROOT / "docs" / "evaluate.md").read_text(encoding="utf-8"))
    assert [block.slow for block in blocks] == [False, True, False]
    assert all(block.commands for block in blocks)


@pytest.mark.slow  # each page's commands run in processes of their own
@pytest.mark.xdist_group("doc_outputs")  # one process: the pages' first `coconcepts demo --out demo` runs once
@pytest.mark.parametrize("page", GENERATED, ids=lambda page: page.name)
def test_a_pages_command_outputs_are_the_commands_own(page):
    text = page.read_text(encoding="utf-8")
    assert doc_outputs.regenerate(text, quick=True) == text, (
        f"{page.name} shows outputs that the commands no longer print: run python tools/doc_outputs.py"
    )


def test_the_games_page_shows_a_terminal_and_a_python_session():
    blocks = doc_outputs.find_blocks((ROOT / "docs" / "game.md").read_text(encoding="utf-8"))
    assert [block.language for block in blocks] == ["console", "pycon"]
    assert any("guess" in command for command in blocks[0].commands)
    assert any("next_question" in statement or "questions()" in statement for statement in blocks[1].commands)


def test_a_python_session_is_run_and_its_outputs_written():
    text = (
        "<!-- doc-output -->\n```pycon\n>>> x = [1,\n...      2]\n>>> x\nstale\n>>> for k in x:\n...     print(k)\n"
        ">>> None\n```\n"
    )
    new = doc_outputs.regenerate(text)
    assert new == (
        "<!-- doc-output -->\n```pycon\n>>> x = [1,\n...      2]\n>>> x\n[1, 2]\n>>> for k in x:\n...     print(k)\n"
        "1\n2\n>>> None\n```\n"
    )
    with pytest.raises(RuntimeError, match="ZeroDivisionError"):
        doc_outputs.regenerate("<!-- doc-output -->\n```pycon\n>>> 1 / 0\n```\n")


def test_a_changed_output_is_seen(tmp_path):
    # The comparison can fail: a page whose block shows another output is rewritten.
    text = "<!-- doc-output -->\n```console\n$ coconcepts --version\ncoconcepts 0.0.0\n```\n"
    new = doc_outputs.regenerate(text)
    assert new != text and "$ coconcepts --version\ncoconcepts " in new
    assert doc_outputs.regenerate(new) == new


def test_a_command_in_an_empty_folder_runs_once_and_leaves_its_files():
    # Two pages that start alike: the second is given the first's output and files.
    write = "python -c \"open('made.txt', 'w').write('made')\""
    text = f"<!-- doc-output -->\n```console\n$ {write}\n$ cat made.txt\n```\n"
    first = doc_outputs.regenerate(text)
    assert write in doc_outputs.FIRST_RUNS and "cat made.txt" not in doc_outputs.FIRST_RUNS
    assert doc_outputs.regenerate(text) == first and first.endswith("$ cat made.txt\nmade\n```\n")
