"""Twenty questions, the paper's game reversed: the robot asks until it is sure, then names the noun.

The state is the answers so far. Beliefs over the nouns are the posterior of the smoothed naive
Bayes model (:mod:`coconcepts.game.naive_bayes`): a "yes" to "Is it hard?" says the object is
hard, a "no" that it is soft (the antonym), "don't know" (or "maybe") says nothing. A "yes" to
"Is it a box?" settles the noun, a "no" rules the box out.

The questions are about the unasked axes (put as "Is it <pole>?" for the pole the robot thinks
less likely, the more telling "yes") and, with ``ask_nouns``, the nouns not yet ruled out ("Is it
a box?"). Each has its expected information gain over the nouns,
``IG = H(N | answers) - sum_{reply in yes, no} P(reply) H(N | answers, reply)`` in bits (for a
noun question the binary entropy of its posterior), and its expected number of questions to the
end: one, plus the :func:`search_cost` of the posterior after the reply (what asking the nouns
one by one, likeliest first, would still take). The default ``rule="fewest-questions"`` asks the
question of fewest expected questions (an adjective that splits the likely nouns, else the
likeliest noun); ``rule="information-gain"`` the one of largest gain, which with many nouns asks
noun after noun (a noun's gain, the binary entropy of its small posterior, beats a weak
adjective's). On a tie an adjective goes first.
The game ends when the best noun's posterior reaches ``threshold`` (a "yes" to a noun question
makes it 1), after ``max_questions`` questions, or when no question left can teach anything.

The nouns none of whose learning objects had the answered pole are the ones an answer
*contradicts*. An answer is *surprising* when the robot gave it less than ``surprise_below``
chance (from the posterior before it), or when it contradicts the noun the robot believed in (a
posterior of at least one half before the answer). Smoothing keeps every noun possible: a
surprising answer lowers a noun, it does not rule it out, so a player's slip (or an object
unlike those learned from) can still end with the right noun.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
import pandas as pd

from ..errors import ParameterError, VocabularyError
from .guess import NounScore, check_adjectives, noun_cooccurrence_scores
from .naive_bayes import AdjectiveNaiveBayes

__all__ = ["RULES", "Answer", "Question", "TwentyQuestions", "entropy", "search_cost"]

#: How the next question is chosen (see the module docstring).
RULES = ("fewest-questions", "information-gain")


def entropy(probabilities: np.ndarray) -> float:
    """Shannon entropy in bits (0 log 0 = 0).

    Examples
    --------
    >>> entropy(np.array([0.5, 0.5])), entropy(np.array([1.0, 0.0]))
    (1.0, 0.0)
    """
    p = np.asarray(probabilities, dtype=float)
    p = p[p > 0]
    return float(-(p * np.log2(p)).sum()) + 0.0


def search_cost(posterior: np.ndarray) -> float:
    """Expected questions to name the noun by asking "Is it a <noun>?", likeliest first.

    The k-th likeliest noun costs k questions, the last one none more than the one before it
    (a "no" to all the others names it).

    Examples
    --------
    >>> search_cost(np.array([0.5, 0.5])), search_cost(np.array([0.25] * 4)), search_cost(np.array([1.0, 0]))
    (1.0, 2.25, 0.0)
    """
    q = np.sort(np.asarray(posterior, dtype=float))[::-1]
    q = q[q > 0]
    if len(q) <= 1:
        return 0.0
    cost = np.arange(1, len(q) + 1, dtype=float)
    cost[-1] = len(q) - 1
    return float(cost @ q)


@dataclass(frozen=True)
class Question:
    """A yes/no question about one axis.

    Attributes
    ----------
    adjective : str or None
        The pole asked about: "Is it <adjective>?" (None for a noun question).
    axis : str or None
        Its axis's name.
    information_gain : float
        Expected information gain over the nouns, in bits.
    probability_yes : float
        The chance the robot gives a "yes".
    noun : str or None
        The noun asked about: "Is it a <noun>?" (None for an adjective question).
    expected_questions : float
        The questions this one and those after it are expected to take, when the ones after it
        ask for the nouns one by one (:func:`search_cost` of the posterior after the reply).
    """

    adjective: str | None
    axis: str | None
    information_gain: float
    probability_yes: float
    noun: str | None = None
    expected_questions: float = float("nan")

    def __post_init__(self) -> None:
        # Plain floats, so that a printed question reads 0.88, not np.float64(0.88).
        for name in ("information_gain", "probability_yes", "expected_questions"):
            object.__setattr__(self, name, float(getattr(self, name)))

    @property
    def word(self) -> str:
        """The noun or the adjective asked about (what :meth:`TwentyQuestions.answer` takes)."""
        return self.noun if self.noun is not None else str(self.adjective)

    @property
    def text(self) -> str:
        """The question as asked."""
        if self.noun is not None:
            return f"Is it {'an' if self.noun[:1].lower() in 'aeiou' else 'a'} {self.noun}?"
        return f"Is it {self.adjective}?"


@dataclass(frozen=True)
class Answer:
    """One reply and what it told the robot.

    Attributes
    ----------
    adjective : str or None
        The pole asked about (None when the question was about a noun).
    yes : bool or None
        The reply; ``None`` for "don't know".
    pole : str or None
        The pole the object has by this reply (the antonym for a "no"); ``None`` if unknown.
    probability : float
        The chance the robot gave this reply just before it (1 for "don't know").
    surprising : bool
        ``probability`` was below the game's ``surprise_below``, or ``against`` is set.
    contradicts : tuple of str
        Nouns none of whose learning objects had ``pole``.
    against : str or None
        The noun the robot believed in (posterior >= 1/2 before the answer) if the answer
        contradicts it.
    noun : str or None
        The noun asked about, for a noun question.
    """

    adjective: str | None
    yes: bool | None
    pole: str | None
    probability: float
    surprising: bool
    contradicts: tuple[str, ...]
    against: str | None = None
    noun: str | None = None


@dataclass(frozen=True, eq=False)
class TwentyQuestions:
    """The state of a game of twenty questions: a fitted model and the answers so far.

    Immutable: :meth:`answer` returns the next state.

    Parameters
    ----------
    model : CoLearner
        Fitted.
    answers : tuple of Answer, default=()
    threshold : float, default=0.9
        Stop once the best noun's posterior reaches it, in (0, 1].
    surprise_below : float, default=0.2
        A reply given less chance than this is surprising, in [0, 1].
    alpha : float, default=1.0
        Laplace pseudo-count of the naive Bayes model.
    ask_nouns : bool, default=True
        Also ask "Is it a <noun>?" when that is the best question.
    max_questions : int, default=20
        Name the noun after this many questions at the latest.
    rule : {"fewest-questions", "information-gain"}, default="fewest-questions"
        Ask the question after which the game is expected to end soonest, or the one of largest
        expected information gain.

    Examples
    --------
    >>> from coconcepts.data.paper import table_i_labels
    >>> from coconcepts.data.synthetic import make_feature_table
    >>> from coconcepts.concepts.colearner import CoLearner
    >>> t = make_feature_table(table_i_labels(), seed=0)
    >>> model = CoLearner(random_state=0).fit(t.features, t.nouns, t.poles, modalities=t.modalities)
    >>> game = TwentyQuestions(model, ask_nouns=False, rule="information-gain")
    >>> game.next_question().text
    'Is it edgy?'
    >>> game = game.answer("edgy", True)
    >>> game.ranking()[0].noun
    'box'
    >>> TwentyQuestions(model).next_question().text  # four nouns: asking for one pays more
    'Is it a cylinder?'
    """

    model: object
    answers: tuple[Answer, ...] = ()
    threshold: float = 0.9
    surprise_below: float = 0.2
    alpha: float = 1.0
    ask_nouns: bool = True
    max_questions: int = 20
    rule: str = "fewest-questions"
    bayes: AdjectiveNaiveBayes = field(init=False, repr=False)

    def __post_init__(self) -> None:
        if isinstance(self.max_questions, bool) or not isinstance(self.max_questions, int) or self.max_questions < 1:
            raise ParameterError(f"max_questions must be a positive integer, not {self.max_questions!r}")
        if self.rule not in RULES:
            raise ParameterError(f"rule must be one of {RULES}, not {self.rule!r}")
        if not 0.0 < float(self.threshold) <= 1.0:
            raise ParameterError(f"threshold must be in (0, 1], not {self.threshold!r}")
        if not 0.0 <= float(self.surprise_below) <= 1.0:
            raise ParameterError(f"surprise_below must be in [0, 1], not {self.surprise_below!r}")
        object.__setattr__(self, "bayes", AdjectiveNaiveBayes.from_model(self.model, alpha=self.alpha))

    @property
    def poles(self) -> tuple[str, ...]:
        """The poles the answers have established."""
        return tuple(answer.pole for answer in self.answers if answer.pole is not None)

    @property
    def asked_axes(self) -> tuple[str, ...]:
        """The axes already asked about (whatever the reply)."""
        vocabulary = self.model.vocabulary_
        return tuple(vocabulary.axis_of(a.adjective).name for a in self.answers if a.adjective is not None)

    @property
    def asked_nouns(self) -> tuple[str, ...]:
        """The nouns already asked about."""
        return tuple(answer.noun for answer in self.answers if answer.noun is not None)

    @property
    def ruled_out(self) -> tuple[str, ...]:
        """The nouns a "no" ruled out."""
        return tuple(answer.noun for answer in self.answers if answer.noun is not None and answer.yes is False)

    @property
    def confirmed(self) -> str | None:
        """The noun a "yes" confirmed, if any."""
        return next((a.noun for a in self.answers if a.noun is not None and a.yes), None)

    def posterior(self) -> pd.Series:
        """P(noun | answers so far), indexed by noun (if every noun was ruled out: as if none were)."""
        nouns = list(self.bayes.nouns)
        posterior = self.bayes.posterior(self.poles)
        if self.confirmed is not None:
            posterior = np.array([float(noun == self.confirmed) for noun in nouns])
        elif self.ruled_out:
            kept = posterior * np.array([noun not in self.ruled_out for noun in nouns])
            posterior = kept / kept.sum() if kept.sum() > 0 else posterior
        return pd.Series(posterior, index=nouns)

    def ranking(self) -> list[NounScore]:
        """Every noun by posterior, best first, with c_n (Eq. 6) of the established poles."""
        posterior = self.posterior()
        c_n = noun_cooccurrence_scores(self.model, self.poles) if self.poles else pd.Series(0.0, index=posterior.index)
        order = sorted(range(len(posterior)), key=lambda k: (-posterior.iloc[k], k))
        return [NounScore(posterior.index[k], float(c_n.iloc[k]), float(posterior.iloc[k])) for k in order]

    def questions(self) -> list[Question]:
        """Every question left, the one :attr:`rule` prefers first."""
        posterior = self.posterior().to_numpy()
        before = entropy(posterior)
        asked = set(self.asked_axes)
        found = []
        for position, axis in enumerate(self.model.vocabulary_.axes):
            if axis.name in asked:
                continue
            p_first = self.bayes.predictive(posterior, axis.first)
            after = p_first * entropy(self.bayes.update(posterior, axis.first)) + (1 - p_first) * entropy(
                self.bayes.update(posterior, axis.second)
            )
            cost = 1 + p_first * search_cost(self.bayes.update(posterior, axis.first)) + (1 - p_first) * search_cost(
                self.bayes.update(posterior, axis.second)
            )
            adjective, p_yes = (axis.first, p_first) if p_first <= 0.5 else (axis.second, 1 - p_first)
            found.append((position, Question(adjective, axis.name, max(before - after, 0.0), p_yes, None, cost)))
        if self.ask_nouns and self.confirmed is None:
            asked = set(self.asked_nouns)
            for position, (noun, p) in enumerate(zip(self.bayes.nouns, posterior, strict=True), start=len(found)):
                if noun in asked or p <= 0:
                    continue
                # A "yes" leaves no doubt, a "no" the others renormalised.
                rest = np.delete(posterior, list(self.bayes.nouns).index(noun))
                after = (1 - p) * entropy(rest / rest.sum()) if rest.sum() > 0 else 0.0
                cost = 1 + (1 - p) * (search_cost(rest / rest.sum()) if rest.sum() > 0 else 0.0)
                found.append((position + 1000, Question(None, None, max(before - after, 0.0), float(p), noun, cost)))
        if self.rule == "fewest-questions":
            found.sort(key=lambda item: (round(item[1].expected_questions, 12), -round(item[1].information_gain, 12),
                                         item[0]))
        else:
            found.sort(key=lambda item: (-round(item[1].information_gain, 12), item[0]))
        return [question for _, question in found]

    @property
    def finished(self) -> bool:
        """Sure enough, out of questions, or none left that could teach anything."""
        if self.posterior().max() >= self.threshold or len(self.answers) >= self.max_questions:
            return True
        if len(self.ruled_out) == len(self.bayes.nouns):
            return True
        remaining = self.questions()
        return not remaining or max(q.information_gain for q in remaining) <= 1e-12

    def next_question(self) -> Question | None:
        """The question :attr:`rule` prefers, or ``None`` once the game is :attr:`finished`."""
        return None if self.finished else self.questions()[0]

    def answer(self, word: str, yes: bool | None) -> TwentyQuestions:
        """The state after replying ``yes`` (True, False, or None for "don't know") to "Is it <word>?".

        ``word`` is an adjective ("Is it hard?") or a noun ("Is it a box?").

        Raises
        ------
        VocabularyError
            ``word`` is unknown, or its axis (or noun) was asked already.
        """
        nouns = {noun.lower(): noun for noun in self.bayes.nouns}
        if str(word).strip().lower() in nouns:
            return self._answer_noun(nouns[str(word).strip().lower()], yes)
        (adjective,) = check_adjectives(self.model, [word])
        axis = self.model.vocabulary_.axis_of(adjective)
        if axis.name in self.asked_axes:
            raise VocabularyError(f"the axis {axis.name!r} was asked about already")
        if yes is None:
            reply = Answer(adjective, None, None, 1.0, False, ())
        else:
            pole = adjective if yes else axis.other(adjective)
            posterior = self.posterior()
            probability = self.bayes.predictive(posterior.to_numpy(), pole)
            column = self.bayes.adjectives.index(pole)
            never = tuple(
                noun for noun, count in zip(self.bayes.nouns, self.bayes.counts[:, column], strict=True) if count == 0
            )
            believed = str(posterior.idxmax()) if posterior.max() >= 0.5 else None
            against = believed if believed in never else None
            surprising = probability < self.surprise_below or against is not None
            reply = Answer(adjective, bool(yes), pole, probability, surprising, never, against)
        return replace(self, answers=(*self.answers, reply))

    def _answer_noun(self, noun: str, yes: bool | None) -> TwentyQuestions:
        if noun in self.asked_nouns:
            raise VocabularyError(f"the noun {noun!r} was asked about already")
        p = float(self.posterior()[noun])
        probability = 1.0 if yes is None else (p if yes else 1 - p)
        surprising = yes is not None and probability < self.surprise_below
        reply = Answer(None, None if yes is None else bool(yes), None, probability, surprising, (), None, noun)
        return replace(self, answers=(*self.answers, reply))
