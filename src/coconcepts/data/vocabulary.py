"""Nouns and adjective axes (antonym pairs), and looking words up in them."""

from __future__ import annotations

import difflib
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from ..errors import VocabularyError

__all__ = ["Axis", "Vocabulary", "check_word", "suggest"]

AXIS_SEPARATOR = "-"
#: Characters no word may hold: they separate words in the games' lists and cells in a table.
SEPARATORS = ",;"


def check_word(word, kind: str = "word") -> str:
    """``word`` if it is one printable word, else a :class:`VocabularyError` saying what is wrong.

    The one rule for a noun or a pole, wherever it comes from (a table, a lesson typed in the
    terminal or sent by the page, the library): no control or separator character (a carriage
    return, NUL, TAB, U+2028 ... would split a row of a file or a line of a list), no comma or
    semicolon, no space at either end, not empty. Spaces inside (``"tennis ball"``) are kept.

    Examples
    --------
    >>> check_word("ball", "noun")
    'ball'
    >>> check_word("a\\rb", "noun")
    Traceback (most recent call last):
    ...
    coconcepts.errors.VocabularyError: a noun is one printable word, not 'a\\rb' (it holds '\\r')
    """
    text = str(word)
    bad = next((c for c in text if not c.isprintable() or c in SEPARATORS), None)
    if bad is not None:
        raise VocabularyError(f"a {kind} is one printable word, not {text[:60]!r} (it holds {bad!r})")
    if not text.strip() or text != text.strip():
        raise VocabularyError(f"a {kind} is one printable word without spaces at its ends, not {text[:60]!r}")
    return text


@dataclass(frozen=True)
class Axis:
    """An adjective axis: a pair of antonyms such as hard–soft.

    Parameters
    ----------
    first, second : str
        The two poles, in the order the axis is named (``"hard-soft"``).

    Examples
    --------
    >>> axis = Axis.parse("hard-soft")
    >>> axis.name, axis.poles, axis.other("soft")
    ('hard-soft', ('hard', 'soft'), 'hard')
    """

    first: str
    second: str

    def __post_init__(self) -> None:
        for pole in (self.first, self.second):
            if not pole or AXIS_SEPARATOR in pole or pole != pole.strip():
                raise VocabularyError(
                    f"a pole must be a non-empty word without {AXIS_SEPARATOR!r}, not {pole!r}"
                )
            check_word(pole, "pole")
        if self.first == self.second:
            raise VocabularyError(f"an axis needs two different poles, not {self.first!r} twice")

    @classmethod
    def parse(cls, name: str) -> Axis:
        """The axis named ``"<pole>-<pole>"``."""
        parts = str(name).split(AXIS_SEPARATOR)
        if len(parts) != 2:
            raise VocabularyError(
                f"an axis is named '<pole>{AXIS_SEPARATOR}<pole>' (e.g. 'hard-soft'), not {name!r}"
            )
        return cls(parts[0].strip(), parts[1].strip())

    @property
    def name(self) -> str:
        """``"<first>-<second>"``."""
        return f"{self.first}{AXIS_SEPARATOR}{self.second}"

    @property
    def poles(self) -> tuple[str, str]:
        """The two poles."""
        return (self.first, self.second)

    def pick(self, first_score, second_score):
        """The pole of the larger score, the first pole on a tie; element by element for arrays.

        The one rule by which every prediction, table and count of the project reads a pole off
        its axis's two scores.

        Examples
        --------
        >>> axis = Axis.parse("hard-soft")
        >>> axis.pick(0.4, 0.6), axis.pick(0.5, 0.5)
        ('soft', 'hard')
        >>> axis.pick(np.array([0.7, 0.2]), np.array([0.3, 0.8])).tolist()
        ['hard', 'soft']
        """
        chosen = np.where(np.asarray(first_score) >= np.asarray(second_score), self.first, self.second)
        return str(chosen) if chosen.ndim == 0 else chosen

    def other(self, pole: str) -> str:
        """The antonym of ``pole`` on this axis."""
        if pole == self.first:
            return self.second
        if pole == self.second:
            return self.first
        raise VocabularyError(f"{pole!r} is not a pole of the axis {self.name!r}")


@dataclass(frozen=True)
class Vocabulary:
    """The nouns and adjective axes a model knows.

    Parameters
    ----------
    nouns : tuple of str
        The noun categories, in a fixed order.
    axes : tuple of Axis
        The adjective axes, in a fixed order; no pole may occur twice.

    Examples
    --------
    >>> vocabulary = Vocabulary.create(["box", "ball"], ["hard-soft", "round-edgy"])
    >>> vocabulary.adjectives
    ('hard', 'soft', 'round', 'edgy')
    >>> vocabulary.axis_of("edgy").name
    'round-edgy'
    """

    nouns: tuple[str, ...]
    axes: tuple[Axis, ...]

    def __post_init__(self) -> None:
        if len(set(self.nouns)) != len(self.nouns):
            raise VocabularyError(f"a noun occurs twice in {list(self.nouns)}")
        poles = [pole for axis in self.axes for pole in axis.poles]
        repeated = sorted({pole for pole in poles if poles.count(pole) > 1})
        if repeated:
            raise VocabularyError(f"the pole(s) {repeated} belong to more than one axis")
        clash = sorted(set(poles) & set(self.nouns))
        if clash:
            raise VocabularyError(f"{clash} is used both as a noun and as an adjective")

    @classmethod
    def create(cls, nouns: Iterable[str], axes: Iterable[str | Axis]) -> Vocabulary:
        """A vocabulary from noun strings and axis names (or :class:`Axis` objects)."""
        parsed = tuple(axis if isinstance(axis, Axis) else Axis.parse(axis) for axis in axes)
        return cls(tuple(str(noun) for noun in nouns), parsed)

    @property
    def adjectives(self) -> tuple[str, ...]:
        """Every pole, axis by axis (first pole, then second)."""
        return tuple(pole for axis in self.axes for pole in axis.poles)

    @property
    def axis_names(self) -> tuple[str, ...]:
        """The axes' names."""
        return tuple(axis.name for axis in self.axes)

    def axis(self, name: str) -> Axis:
        """The axis called ``name``."""
        for axis in self.axes:
            if axis.name == name:
                return axis
        raise VocabularyError(_unknown("axis", name, self.axis_names))

    def axis_of(self, adjective: str) -> Axis:
        """The axis ``adjective`` is a pole of."""
        for axis in self.axes:
            if adjective in axis.poles:
                return axis
        raise VocabularyError(_unknown("adjective", adjective, self.adjectives))

    def check_noun(self, noun: str) -> str:
        """``noun`` if it is known, else a :class:`VocabularyError` naming the nearest."""
        if noun not in self.nouns:
            raise VocabularyError(_unknown("noun", noun, self.nouns))
        return noun

    def to_dict(self) -> dict:
        """Plain data for JSON."""
        return {"nouns": list(self.nouns), "axes": list(self.axis_names)}

    @classmethod
    def from_dict(cls, data: dict) -> Vocabulary:
        """Inverse of :meth:`to_dict`."""
        return cls.create(data["nouns"], data["axes"])


def suggest(word: str, known: Sequence[str], n: int = 3) -> list[str]:
    """The known words closest to ``word`` (by spelling), best first."""
    return difflib.get_close_matches(str(word), list(known), n=n, cutoff=0.5)


def _unknown(kind: str, word: str, known: Sequence[str]) -> str:
    close = suggest(word, known)
    hint = f"; did you mean {' or '.join(repr(c) for c in close)}?" if close else ""
    return f"unknown {kind} {word!r}{hint} (known: {', '.join(known)})"
