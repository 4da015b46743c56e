"""Every relative link of the README and the docs leads somewhere: the file exists, the anchor is a heading.

An anchor is checked as GitHub makes one from a heading (lowercase; punctuation but ``-`` and
``_`` dropped; each space a ``-``; a repeated heading gets ``-1``, ``-2``, ...), so a link that
works on the repository's page passes and one that lands at the top of the page does not.
Links inside code blocks and inline code are text, not links; links to other sites are not
fetched (nothing is downloaded in the tests).
"""

from __future__ import annotations

import re
import unicodedata
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
#: The README, the docs, and the two pages beside them that they link to.
PAGES = [
    page
    for page in (ROOT / "README.md", ROOT / "CONTRIBUTING.md", *sorted((ROOT / "docs").glob("*.md")),
                 ROOT / "benchmarks" / "README.md")
    if page.exists()
]
FENCE = re.compile(r"^(```|~~~).*?^\1", re.M | re.S)
INLINE_CODE = re.compile(r"`[^`\n]*`")
LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
HEADING = re.compile(r"^#{1,6}\s+(.*?)\s*#*\s*$", re.M)


def prose(text: str) -> str:
    """The text without its code: fenced blocks and inline code become blank."""
    return INLINE_CODE.sub("", FENCE.sub("", text))


def slug(heading: str) -> str:
    """GitHub's anchor of a heading's text.

    Examples
    --------
    >>> slug("Co-occurrence by its evidence (beyond the paper, issue 18) — `concepts/x.py`")
    'co-occurrence-by-its-evidence-beyond-the-paper-issue-18--conceptsxpy'
    >>> slug("The [page](game.md) of *serve*")
    'the-page-of-serve'
    """
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # a link in a heading shows its text
    text = re.sub(r"<[^>]+>", "", text).lower()
    kept = (c for c in text if c in " -_" or c.isalnum() or unicodedata.category(c).startswith("M"))
    return "".join(kept).replace(" ", "-")


def anchors(page: Path) -> set[str]:
    """The anchors of a page's headings (outside code blocks), repeats numbered as GitHub does."""
    found: set[str] = set()
    seen: dict[str, int] = {}
    for match in HEADING.finditer(FENCE.sub("", page.read_text(encoding="utf-8"))):
        base = slug(match[1])
        count = seen.get(base, 0)
        seen[base] = count + 1
        found.add(base if count == 0 else f"{base}-{count}")
    return found


def broken_links(page: Path) -> list[str]:
    """The relative links of a page that lead nowhere, each with the reason."""
    broken = []
    for match in LINK.finditer(prose(page.read_text(encoding="utf-8"))):
        target = match[1]
        if re.match(r"^[a-z][a-z0-9+.-]*:", target, re.I):  # https:, mailto:: another site
            continue
        path, _, anchor = target.partition("#")
        file = (page.parent / path).resolve() if path else page
        if not file.exists():
            broken.append(f"{target}: no file {file.relative_to(ROOT) if file.is_relative_to(ROOT) else file}")
        elif anchor and file.suffix == ".md" and anchor not in anchors(file):
            broken.append(f"{target}: no heading of {file.name} has the anchor #{anchor}")
    return broken


@pytest.mark.parametrize("page", PAGES, ids=lambda page: str(page.relative_to(ROOT)))
def test_every_relative_link_and_anchor_leads_somewhere(page):
    assert broken_links(page) == []


def test_the_pages_are_found_and_have_links():
    names = {str(page.relative_to(ROOT)) for page in PAGES}
    assert {"README.md", "docs/README.md", "docs/method.md", "docs/game.md"} <= names
    assert sum(len(LINK.findall(prose(page.read_text(encoding="utf-8")))) for page in PAGES) > 20


def test_a_broken_link_and_a_wrong_anchor_are_seen(tmp_path):
    # The check can fail: a missing file, a missing anchor; a right anchor, a repeat and code pass.
    page = tmp_path / "page.md"
    page.write_text(
        "# A title\n\n## Twice\n\n## Twice\n\n[ok](#a-title) [repeat](#twice-1) `[code](nowhere.md)`\n\n"
        "```\n[in a block](nowhere.md)\n# not a heading\n```\n\n[gone](nowhere.md) [bad](#not-a-title) "
        "[block](#not-a-heading) [site](https://example.org/x.md)\n",
        encoding="utf-8",
    )
    assert [line.split(":")[0] for line in broken_links(page)] == ["nowhere.md", "#not-a-title", "#not-a-heading"]
