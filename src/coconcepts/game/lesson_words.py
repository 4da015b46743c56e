"""The words of a lesson, checked: a noun that is one printable word and no adjective, poles of the axes.

The page, the terminal and the library give a lesson's words through these two functions, so
that every surface judges them by one rule (:func:`coconcepts.data.vocabulary.check_word`, the
case of known nouns, a pole on one axis only).
"""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd

from ..data.vocabulary import Axis, Vocabulary, check_word, suggest
from ..errors import VocabularyError
from .guess import parse_words
from .lessons import Lesson

__all__ = ["checked_lesson", "poles_from_words"]


def checked_lesson(vocabulary: Vocabulary, names, object_id: str, features: pd.Series, noun: str,
                   poles: Mapping[str, str] | None = None, *, source: str = "", game: str = "", teacher: str = "",
                   origin: str = "") -> Lesson:
    """A checked lesson of the (grown) ``vocabulary``, with the model's feature ``names``.

    A noun that is one printable word, no adjective and not a known noun in other case; poles
    that fit the vocabulary; the features renamed and ordered as the model's.
    """
    noun = check_word(str(noun).strip(), "noun")
    same = {known.casefold(): known for known in vocabulary.nouns}.get(noun.casefold(), noun)
    if same != noun:
        raise VocabularyError(f"the noun {noun!r} differs from the known {same!r} in case only; write {same!r}")
    if noun in vocabulary.adjectives:
        raise VocabularyError(f"{noun!r} is an adjective, not a noun (nouns: {', '.join(vocabulary.nouns)})")
    poles = dict(poles or {})
    axes = [vocabulary.axis(name) if name in vocabulary.axis_names else Axis.parse(name) for name in poles]
    # The grown vocabulary must hold together: a pole on one axis only, no noun as a pole.
    Vocabulary((*vocabulary.nouns, noun) if noun not in vocabulary.nouns else vocabulary.nouns,
               tuple(dict.fromkeys([*vocabulary.axes, *axes])))
    names = [str(n) for n in names]
    features = pd.Series(features).copy()
    if list(map(str, features.index)) != names:
        features.index = [str(i).split(":", 1)[1] if ":" in str(i) else str(i) for i in features.index]
        if sorted(features.index) != sorted(names):
            raise VocabularyError(f"the features of {object_id!r} are not those the model was learned with")
        features = features.reindex(names)
    return Lesson(str(object_id), features.astype(float), noun, poles, source=source, game=game,
                  teacher=teacher or "", origin=origin)


def poles_from_words(vocabulary: Vocabulary, words) -> dict[str, str]:
    """Axis name to pole for words such as ``"soft tall"``; ``"light/heavy"`` is a new pole and its opposite.

    Raises
    ------
    VocabularyError
        An unknown word (naming the nearest, and how to give a new adjective), or two poles
        of one axis.
    """
    lower = {pole.lower(): pole for pole in vocabulary.adjectives}
    poles: dict[str, str] = {}
    for word in parse_words(words) if isinstance(words, str) else list(words):
        if "/" in word:
            pole, _, opposite = (part.strip() for part in word.partition("/"))
            axis = next((a for a in vocabulary.axes if set(a.poles) == {pole, opposite}), None)
            axis = axis or Axis(pole, opposite)
        else:
            pole = word if word in vocabulary.adjectives else lower.get(word.lower(), "")
            if not pole:
                close = suggest(word, vocabulary.adjectives)
                hint = f"did you mean {' or '.join(repr(c) for c in close)}? " if close else ""
                raise VocabularyError(
                    f"I don't know the adjective {word!r}; {hint}"
                    f"a new one goes with its opposite, as {word}/<opposite>"
                )
            axis = vocabulary.axis_of(pole)
        if axis.name in poles and poles[axis.name] != pole:
            raise VocabularyError(f"{poles[axis.name]!r} and {pole!r} are both poles of {axis.name!r}: give one")
        poles[axis.name] = pole
    return poles
