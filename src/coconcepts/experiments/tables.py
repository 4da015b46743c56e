"""Tables III, IV and VIII of the paper from a fitted co-learner, scored strictly.

* :func:`prototype_summary` (Tables III and IV): per noun and per pole, how many features of
  each modality are '+', '-' and '*', the most relevant features by name, and the full strings
  where the features are few enough to print.
* :func:`game_rows` (Table VIII, "What object is it?"): nouns ranked by c_n (Eq. 6) for a set of
  adjectives, tied nouns in a given order (the CLI passes ``coconcepts guess``'s), each row
  scored strictly against a reference: the paper's two nouns, or the nouns of the objects that
  carry the adjectives (:func:`frequent_combinations`).

Strict means that a tie never counts as agreement: "same top noun" needs the reference's first
noun strictly above every other noun; "same pair" the reference's two strictly above the rest;
"exact order" the pair, in the reference's order (strictly above when the reference's
confidences differ, equal when the reference ties them, as the paper's 69% / 69% row does).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Sequence
from itertools import combinations

import numpy as np

from ..concepts.combination import noun_cooccurrence
from ..concepts.prototype_strings import adjective_prototype_frame, noun_prototype_frame
from ..data.table import FeatureTable

__all__ = [
    "FLIP_AT_02",
    "MAX_PRINTED_FEATURES",
    "NounOrder",
    "chosen_pole_confidence",
    "disagreement",
    "frequent_combinations",
    "game_rows",
    "learning_gaps",
    "perception_figures",
    "prototype_summary",
    "strict_agreement",
]

#: Eq. 7 (c in {0, 1}, the pair normalised) turns perception's pole over at w_na = 0.2 only below this s_perc.
FLIP_AT_02 = 0.625

#: Prototype strings are printed in full up to this many features (the paper has 100).
MAX_PRINTED_FEATURES = 150
_TIE = 1e-12

#: ``noun_order(model, adjectives)``: every noun, in the order a ranking of them shows ties.
NounOrder = Callable[[object, Sequence[str]], Sequence[str]]


def _labels_summary(
    labels: np.ndarray, means: np.ndarray, names, modalities, n_top: int, raw_means: np.ndarray | None = None
) -> dict:
    counts, raw_counts = {}, {}
    # The paper's reading: its features are not standardised, so a relevant feature whose
    # (unstandardised) mean is positive reads '+', whatever the population's mean.
    raw = labels.copy()
    if raw_means is not None:
        relevant = labels != "*"
        raw[relevant] = np.where(raw_means[relevant] > 0, "+", "-")
    for modality in dict.fromkeys(modalities):
        here = np.asarray(modalities) == modality
        counts[modality] = {symbol: int(np.sum(labels[here] == symbol)) for symbol in "+-*"}
        raw_counts[modality] = {symbol: int(np.sum(raw[here] == symbol)) for symbol in "+-*"}
    relevant = np.flatnonzero(labels != "*")
    strongest = relevant[np.argsort(-np.abs(means[relevant]), kind="stable")][:n_top]
    top = [
        {"feature": str(names[k]), "modality": str(modalities[k]), "label": str(labels[k]), "mean": float(means[k])}
        for k in strongest
    ]
    return {"counts": counts, "counts_unstandardised": raw_counts, "top": top}


def prototype_summary(model, *, n_top: int = 3) -> dict:
    """Tables III and IV, summarised per modality, of a fitted :class:`~coconcepts.CoLearner`.

    Parameters
    ----------
    model : CoLearner
        Fitted.
    n_top : int
        How many relevant features to name per category: those whose mean lies farthest from
        the population's (in standard deviations of the learning set).

    Returns
    -------
    dict
        ``modalities`` (name -> number of features), ``nouns`` and ``adjectives`` (category ->
        ``counts`` of '+', '-', '*' per modality; ``counts_unstandardised``, the same relevant
        features read as the paper's unstandardised ones are, '+' where the feature's mean as
        perceived is positive; and ``top``: the strongest relevant features with their label
        and standardised mean) and ``strings`` (the paper's printed strings,
        category -> modality -> string) when there are at most :data:`MAX_PRINTED_FEATURES`
        features, else None.
    """
    names, modalities = model.feature_names_in_, list(model.modalities_)
    clf = model.noun_classifier_

    def raw(means: np.ndarray) -> np.ndarray:
        # Back from the learning set's standard units to the features as perception gave them.
        return np.asarray(model.center_) + np.asarray(means) * np.asarray(model.scale_)

    nouns = {}
    for noun in model.vocabulary_.nouns:
        k = int(np.searchsorted(clf.classes_, noun))
        nouns[noun] = _labels_summary(
            clf.relevance_[k], clf.means_[k], names, modalities, n_top, raw(clf.means_[k])
        )
    adjectives = {}
    for axis in model.vocabulary_.axes:
        axis_clf = model.axis_classifiers_[axis.name]
        for pole in axis.poles:
            k = int(np.searchsorted(axis_clf.classes_, pole))
            adjectives[pole] = _labels_summary(
                axis_clf.relevance_[k], axis_clf.means_[k], names, modalities, n_top, raw(axis_clf.means_[k])
            )
    strings = None
    if len(names) <= MAX_PRINTED_FEATURES:
        strings = {
            "nouns": noun_prototype_frame(model).to_dict("index"),
            "adjectives": adjective_prototype_frame(model).to_dict("index"),
        }
    return {
        "modalities": dict(Counter(modalities)),
        "nouns": nouns,
        "adjectives": adjectives,
        "strings": strings,
    }


def strict_agreement(scores: dict[str, float], reference: Sequence[str], reference_percent=None) -> dict:
    """Whether ranked ``scores`` agree with a reference ranking, ties never counting as agreement.

    Parameters
    ----------
    scores : dict of str to float
        Our score of every noun.
    reference : sequence of str
        The reference's best nouns, best first (one or two); with one, every other noun is
        taken to be tied below it (the paper's "Others (0%)").
    reference_percent : sequence of float, optional
        The reference's confidences; equal ones mean the reference ties the two.

    Returns
    -------
    dict
        ``top``, ``pair``, ``order``: bools.

    Examples
    --------
    >>> strict_agreement({"box": 1.0, "cup": 0.75, "ball": 0.5}, ["box", "cup"], [73, 53])
    {'top': True, 'pair': True, 'order': True}
    >>> strict_agreement({"box": 1.0, "cup": 1.0, "ball": 1.0}, ["cup", "ball"], [69, 69])
    {'top': False, 'pair': False, 'order': False}
    """
    first = reference[0]
    others = [s for noun, s in scores.items() if noun not in reference]
    top = all(scores[first] > s + _TIE for noun, s in scores.items() if noun != first)
    if len(reference) == 1:
        flat = len(others) < 2 or max(others) - min(others) <= _TIE
        return {"top": top, "pair": top, "order": top and flat}
    second = reference[1]
    pair = all(min(scores[first], scores[second]) > s + _TIE for s in others)
    tied_in_reference = reference_percent is not None and reference_percent[0] == reference_percent[1]
    if tied_in_reference:
        order = pair and abs(scores[first] - scores[second]) <= _TIE
    else:
        order = pair and scores[first] > scores[second] + _TIE
    return {"top": top, "pair": pair, "order": order}


def _ranked(model, adjectives: Sequence[str], noun_order: NounOrder | None) -> list[tuple[str, float]]:
    weights = model.cooccurrence_weights_.loc[list(model.vocabulary_.nouns)]
    columns = [list(weights.columns).index(a) for a in adjectives]
    c_n = dict(zip(weights.index, noun_cooccurrence(weights.to_numpy(), np.array([columns]))[0], strict=True))
    order = list(noun_order(model, adjectives)) if noun_order is not None else list(weights.index)
    position = {noun: k for k, noun in enumerate(order)}
    # Ties of c_n keep the given order; a stable sort on the rounded score does exactly that.
    ranked = sorted(order, key=lambda noun: (-round(float(c_n[noun]), 12), position[noun]))
    return [(str(noun), float(c_n[noun])) for noun in ranked]


def game_rows(model, games: Sequence[dict], *, noun_order: NounOrder | None = None) -> list[dict]:
    """Table VIII: for each set of adjectives, every noun ranked by c_n (Eq. 6), scored strictly.

    Parameters
    ----------
    model : CoLearner
        Fitted.
    games : sequence of dict
        Each with ``adjectives``, and either ``paper_top_two`` and
        ``paper_confidences_percent`` (the paper's row) or ``carriers`` (noun -> number of
        objects carrying all the adjectives, from :func:`frequent_combinations`).
    noun_order : callable, optional
        ``noun_order(model, adjectives)`` gives every noun in the order in which ties of c_n
        are listed; by default the vocabulary's.

    Returns
    -------
    list of dict
        The game's keys, plus ``ranked`` (noun, c_n) best first and ``agreement``: for a
        paper row the strict ``top``, ``pair``, ``order`` (:func:`strict_agreement`); for a
        data row ``top`` (our strictly first noun is the one most of the carriers have) and
        ``carried`` (every noun tied at our top carries the adjectives in the data).
    """
    rows = []
    for game in games:
        ranked = _ranked(model, list(game["adjectives"]), noun_order)
        scores = dict(ranked)
        row = dict(game) | {"ranked": ranked}
        if "paper_top_two" in game:
            row["agreement"] = strict_agreement(scores, game["paper_top_two"], game["paper_confidences_percent"])
        else:
            carriers = game["carriers"]
            most = max(carriers.values())
            best = ranked[0][1]
            leaders = [noun for noun, score in ranked if abs(score - best) <= _TIE]
            row["agreement"] = {
                "top": len(leaders) == 1 and carriers.get(leaders[0], 0) == most,
                "carried": all(carriers.get(noun, 0) > 0 for noun in leaders),
            }
        rows.append(row)
    return rows


def frequent_combinations(table: FeatureTable, *, sizes: Sequence[int] = (2, 3), per_size: int = 4) -> list[dict]:
    """The adjective combinations most objects carry, with the nouns of those objects.

    Each object counts once (its first row), with its known poles; a combination is a set of
    poles from different axes. For each size, the ``per_size`` combinations carried by the
    most objects are kept (ties in vocabulary order).

    Returns
    -------
    list of dict
        ``adjectives`` (poles in axis order), ``n_objects`` and ``carriers`` (noun -> how many
        of those objects it names, most first).
    """
    first = ~table.objects.duplicated().to_numpy()
    nouns = table.nouns.to_numpy()[first]
    poles = table.poles.to_numpy(dtype=object)[first]
    carried: dict[tuple[str, ...], Counter] = {}
    for noun, known in zip(nouns, poles, strict=True):
        present = tuple(str(p) for p in known if p is not None and not (isinstance(p, float) and np.isnan(p)))
        for size in sizes:
            for combination in combinations(present, size):
                carried.setdefault(combination, Counter())[noun] += 1
    out = []
    for size in sizes:
        of_size = [(c, n) for c, n in carried.items() if len(c) == size]
        of_size.sort(key=lambda item: -sum(item[1].values()))
        for combination, counter in of_size[:per_size]:
            ordered = dict(sorted(counter.items(), key=lambda item: (-item[1], str(item[0]))))
            out.append({"adjectives": list(combination), "n_objects": int(sum(counter.values())), "carriers": ordered})
    return out


def learning_gaps(learn: FeatureTable, test: FeatureTable) -> dict:
    """Test (object, axis) pairs whose noun never had that pole among the learning objects.

    Co-occurrence can only pull such a pair the wrong way: the noun's learning objects all
    had the other pole. Returns ``n_pairs`` (known test pairs), ``n_unseen`` and ``examples``
    (``"object: pole (noun)"``, at most eight).
    """
    learned = {
        (str(n), str(p))
        for n, row in zip(learn.nouns, learn.poles.to_numpy(dtype=object), strict=True)
        for p in row
        if p is not None
    }
    first = ~test.objects.duplicated().to_numpy()
    pairs, unseen = 0, []
    for obj, noun, row in zip(
        test.objects[first], test.nouns[first], test.poles.to_numpy(dtype=object)[first], strict=True
    ):
        for pole in row:
            if pole is None or (isinstance(pole, float) and np.isnan(pole)):
                continue
            pairs += 1
            if (str(noun), str(pole)) not in learned:
                unseen.append(f"{obj}: {pole} ({noun})")
    return {"n_pairs": pairs, "n_unseen": len(unseen), "examples": unseen[:8]}


def disagreement(model, test: FeatureTable) -> dict:
    """Where perception and the noun's co-occurrence disagree on a test object's pole, per axis.

    For each test row and axis with a known pole: perception's pole (the larger s_perc, Eq. 8)
    and co-occurrence's (the pole Table II marks '+' for the noun perception predicts, when it
    marks exactly one of the two; otherwise co-occurrence has no say). Where both speak and
    differ, Eq. 7 flips perception's pole once ``w_na > (2 p - 1) / (2 p)``, p perception's
    s_perc of its pole (with c in {0, 1} and the pair normalised).

    Returns
    -------
    dict
        Per axis name: ``pairs`` (known test pairs), ``informative`` (co-occurrence speaks),
        ``disagree``, ``perception_right`` and ``cooccurrence_right`` (of the disagreements),
        ``s_perc`` (perception's s_perc of its pole in each disagreement) and ``flip_at`` (the
        w_na at which each flips); and ``"all"`` with the counts summed.
    """
    noun_perc, adjective_perc = model.perceptual_scores(test.features)
    weights = model.cooccurrence_weights_.loc[list(model.vocabulary_.nouns)].to_numpy()
    predicted = np.argmax(noun_perc, axis=1)
    adjectives = list(model.vocabulary_.adjectives)
    out: dict = {}
    for axis in model.vocabulary_.axes:
        first, second = adjectives.index(axis.first), adjectives.index(axis.second)
        truth = test.poles[axis.name].to_numpy(dtype=object)
        entry = {
            "pairs": 0,
            "informative": 0,
            "disagree": 0,
            "perception_right": 0,
            "cooccurrence_right": 0,
            "s_perc": [],
            "flip_at": [],
        }
        for row, pole in enumerate(truth):
            if pole is None or (isinstance(pole, float) and np.isnan(pole)):
                continue
            entry["pairs"] += 1
            perceived = axis.pick(adjective_perc[row, first], adjective_perc[row, second])
            c_first, c_second = weights[predicted[row], first], weights[predicted[row], second]
            if c_first == c_second:
                continue
            entry["informative"] += 1
            said = axis.first if c_first > c_second else axis.second
            if said == perceived:
                continue
            p = float(adjective_perc[row, first if perceived == axis.first else second])
            entry["disagree"] += 1
            entry["perception_right"] += int(perceived == pole)
            entry["cooccurrence_right"] += int(said == pole)
            entry["s_perc"].append(p)
            entry["flip_at"].append((2 * p - 1) / (2 * p))
        out[axis.name] = entry
    keys = ("pairs", "informative", "disagree", "perception_right", "cooccurrence_right")
    out["all"] = {key: sum(out[a.name][key] for a in model.vocabulary_.axes) for key in keys}
    return out


def chosen_pole_confidence(model, test: FeatureTable) -> list[float]:
    """s_perc (Eq. 8) of the pole perception chooses, for every test (object, axis) pair with a known pole.

    The figure the paper prints in its Table VI; below 62.5% Eq. 7 can turn it over at w_na = 0.2.
    """
    _, adjective_perc = model.perceptual_scores(test.features)
    chosen: list[float] = []
    for k, axis in enumerate(model.vocabulary_.axes):
        pair = adjective_perc[:, 2 * k : 2 * k + 2]
        known = test.poles[axis.name].notna().to_numpy()
        chosen.extend(float(v) for v in pair[known].max(axis=1))
    return chosen


def perception_figures(model, test: FeatureTable) -> dict:
    """Perception's confidence on ``test``: the chosen pole's median s_perc (:func:`chosen_pole_confidence`),
    the share of those pairs below :data:`FLIP_AT_02`, and the test nouns named by s_perc (Eq. 5), per row."""
    noun_perc, _ = model.perceptual_scores(test.features)
    nouns = np.asarray(model.vocabulary_.nouns)[np.argmax(noun_perc, axis=1)]
    confidence = np.asarray(chosen_pole_confidence(model, test))
    return {
        "median_s_perc": float(np.median(confidence)),
        "below_62_5": float(np.mean(confidence < FLIP_AT_02)),
        "nouns_s_perc": float(np.mean(nouns == test.nouns.to_numpy())),
    }
