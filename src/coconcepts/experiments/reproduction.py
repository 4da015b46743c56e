"""The paper's experiments (Tables III-VIII, Figs. 5a, 5b) on a learning and a test table.

Figs. 5a and 5b break ties of s_comb by s_perc (:func:`break_ties`): at w = 1 the combined
score is the co-occurrence alone, which ties often, and :meth:`Axis.pick
<coconcepts.data.vocabulary.Axis.pick>` and the argmax would hand every tie to the first pole
and the first noun; perception is the evidence left to decide them.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pandas as pd
from joblib import Parallel, delayed

from ..concepts.colearner import CoLearner
from ..concepts.cooccurrence import cooccurrence_prototypes
from ..data.paper import paper_tables
from ..data.table import FeatureTable
from ..evaluation.scoring import accuracies, scored_predictions
from ..seeds import derived_seed, spawn_seeds
from .learning_cv import cross_validated_learning_accuracy, quiet_fit
from .tables import NounOrder, chosen_pole_confidence, disagreement, game_rows, learning_gaps, prototype_summary

__all__ = [
    "REPRODUCTION_DEFAULTS",
    "STEPS",
    "TIE_WEIGHT",
    "break_ties",
    "corrupt_noun_scores",
    "fig_5a_curve",
    "fig_5b_curves",
    "paper_games",
    "run_reproduction",
    "table_accuracies",
]

#: The steps :func:`run_reproduction` reports, in order.
STEPS = (
    "learning prototypes and co-occurrence",
    "learning the SVM baseline",
    "Table V: learning-set accuracy",
    "Table V: cross-validation of the learning set",
    "Fig. 5a: adjective accuracy against w_na",
    "Fig. 5b: noun accuracy against w_an, corrupted perception",
    "Tables III, IV, VI, VII, VIII",
)

#: Weight of s_perc in :func:`break_ties`: far below any difference of s_comb that is not a tie.
TIE_WEIGHT = 1e-9

REPRODUCTION_DEFAULTS = {
    "weights": [round(w, 2) for w in np.linspace(0.0, 1.0, 21)],
    "n_corruption_seeds": 50,
    "corruption_probability": 0.4,
    "table_weight": 0.2,
}


def corrupt_noun_scores(scores: np.ndarray, probability: float, rng: np.random.Generator) -> np.ndarray:
    """Fig. 5b's noise: with ``probability`` per object, every s_perc^n becomes 1 - s_perc^n.

    Examples
    --------
    >>> corrupt_noun_scores(np.array([[0.7, 0.3]]), 1.0, np.random.default_rng(0))
    array([[0.3, 0.7]])
    """
    corrupted = rng.random(len(scores)) < probability
    out = scores.copy()
    out[corrupted] = 1.0 - out[corrupted]
    return out


def break_ties(combined: np.ndarray, perceptual: np.ndarray) -> np.ndarray:
    """s_comb with its ties broken by s_perc: ``combined + TIE_WEIGHT * perceptual``.

    Where two categories' s_comb are equal (to within about 1e-9) the one of larger s_perc
    wins; every other ranking is unchanged.

    Examples
    --------
    At w = 1 both poles have co-occurrence 1 (normalised: 0.5 each); perception says the second.

    >>> break_ties(np.array([[0.5, 0.5]]), np.array([[0.4, 0.6]])).argmax(axis=1).tolist()
    [1]
    """
    return np.asarray(combined, dtype=float) + TIE_WEIGHT * np.asarray(perceptual, dtype=float)


def paper_games() -> list[dict]:
    """The nine adjective sets of the paper's Table VIII, with its two best nouns and confidences."""
    return [
        {
            "adjectives": row["adjectives"],
            "paper_top_two": row["top_two"],
            "paper_confidences_percent": row["confidences_percent"],
        }
        for row in paper_tables()["table_VIII_game"]
    ]


def _fit(learn: FeatureTable, **params) -> CoLearner:
    return quiet_fit(CoLearner(**params), learn)


def table_accuracies(noun_scores, adjective_scores, table: FeatureTable, model) -> dict:
    """Noun, per-axis and overall accuracy of scores in ``model``'s vocabulary order on ``table``."""
    return accuracies(
        noun_scores, adjective_scores, model.vocabulary_, table.nouns.tolist(), table.poles, table.objects.to_numpy()
    )


def _noun_votes(test: FeatureTable, nouns) -> tuple[np.ndarray, np.ndarray]:
    """How :func:`~coconcepts.evaluation.scoring.noun_count` scores: a matrix averaging each
    object's rows of known noun, and the index of each object's noun (for fast sweeps)."""
    known = test.nouns.notna().to_numpy()
    codes, objects = pd.factorize(test.objects.to_numpy()[known])
    votes = np.zeros((len(objects), len(test)))
    votes[codes, np.flatnonzero(known)] = 1.0
    votes /= votes.sum(axis=1, keepdims=True)
    first = np.unique(codes, return_index=True)[1]
    truth = np.array([list(nouns).index(n) for n in test.nouns.to_numpy()[known][first]], dtype=int)
    return votes, truth


def _noun_sweep_one_seed(model, noun_perc, adjective_perc, votes, weights, probability, seed) -> list:
    rng = np.random.default_rng(seed)
    corrupted = corrupt_noun_scores(noun_perc, probability, rng)
    matrix, truth = votes
    out = []
    for weight in weights:
        combined, _ = model.combined_scores(corrupted, adjective_perc, w_an=weight, w_na=0.0)
        predicted = np.argmax(matrix @ break_ties(combined, corrupted), axis=1)
        out.append(float(np.mean(predicted == truth)) if len(truth) else float("nan"))
    return out


def fig_5a_curve(model, test: FeatureTable, weights, *, tie_break: bool = True) -> list[dict]:
    """Fig. 5a: the test part's adjective accuracies (each axis and ``overall``) at each w_na.

    ``tie_break=False`` scores s_comb as ``evaluate`` does, a tie to the first pole (at w_na = 1
    only, in practice; ``benchmarks/calibrate_world.py``)."""
    noun_perc, adjective_perc = model.perceptual_scores(test.features)
    curve = []
    for weight in weights:
        _, adjectives = model.combined_scores(noun_perc, adjective_perc, w_an=0.0, w_na=weight)
        adjectives = break_ties(adjectives, adjective_perc) if tie_break else adjectives
        curve.append(table_accuracies(noun_perc, adjectives, test, model)["adjectives"])
    return curve


def fig_5b_curves(
    model, test: FeatureTable, weights, probability: float, n_seeds: int, seed: int, *, n_jobs: int = 1
) -> tuple[np.ndarray, list[float]]:
    """Fig. 5b: noun accuracy at each w_an, per corruption (rows) and without corruption.

    Corruption k is seeded ``[seed, k]``.
    """
    noun_perc, adjective_perc = model.perceptual_scores(test.features)
    votes = _noun_votes(test, model.vocabulary_.nouns)
    per_seed = Parallel(n_jobs=n_jobs)(
        delayed(_noun_sweep_one_seed)(model, noun_perc, adjective_perc, votes, weights, probability, [seed, k])
        for k in range(n_seeds)
    )
    clean = []
    for weight in weights:
        nouns, _ = model.combined_scores(noun_perc, adjective_perc, w_an=weight, w_na=0.0)
        clean.append(table_accuracies(break_ties(nouns, noun_perc), adjective_perc, test, model)["nouns"])
    return np.asarray(per_seed, dtype=float), clean


def _object_rows(model, baseline, test: FeatureTable, weight: float) -> list[dict]:
    """Tables VI and VII: every test object's poles and nouns with their confidences."""
    noun_perc, adjective_perc = model.perceptual_scores(test.features)
    noun_comb, adjective_comb = model.combined_scores(noun_perc, adjective_perc, w_an=weight, w_na=weight)
    svm_nouns = baseline.predict_nouns(test.features).to_numpy()
    svm_adjectives = baseline.predict_adjectives(test.features).to_numpy()
    vocabulary = model.vocabulary_
    rows = []
    for i, row_id in enumerate(test.features.index):
        row = {"object": str(test.objects.iloc[i]), "row": str(row_id), "noun": test.nouns.iloc[i]}
        row["poles"] = {axis.name: test.poles[axis.name].iloc[i] for axis in vocabulary.axes}
        for name, nouns, adjectives in (
            ("perceptual", noun_perc, adjective_perc),
            ("combined", noun_comb, adjective_comb),
            ("svm", svm_nouns, svm_adjectives),
        ):
            row[name] = {
                "nouns": {noun: float(nouns[i, k]) for k, noun in enumerate(vocabulary.nouns)},
                "adjectives": {a: float(adjectives[i, k]) for k, a in enumerate(vocabulary.adjectives)},
            }
        rows.append(row)
    return rows


def run_reproduction(
    learn: FeatureTable,
    test: FeatureTable,
    *,
    baseline_factory: Callable[[int], object],
    seed: int = 0,
    relevance: str = "rgng",
    weights=None,
    n_corruption_seeds: int | None = None,
    corruption_probability: float | None = None,
    table_weight: float | None = None,
    table_v_folds: int | None = 5,
    games: list[dict] | None = None,
    noun_order: NounOrder | None = None,
    model_seed: int | None = None,
    n_jobs: int = 1,
    on_step: Callable[[str], None] | None = None,
) -> tuple[dict, CoLearner]:
    """Run Sect. III of the paper: learn on ``learn``, evaluate on ``test``.

    Parameters
    ----------
    learn, test : FeatureTable
        The learning and test objects (every noun and pole known in ``learn``).
    baseline_factory : callable
        ``baseline_factory(seed)`` returns an unfitted baseline with ``fit(X, nouns,
        adjectives)``, ``predict_nouns`` and ``predict_adjectives`` (the SVM of Sect. II-H).
    seed : int
        Seeds the co-learner, the baseline and the corruptions of Fig. 5b, each through a
        stream of its own (:func:`coconcepts.seeds.spawn_seeds`; corruption k is seeded
        ``[c, k]`` with c the corruptions' stream), and Table V's cross-validation.
    relevance : str
        The relevance clusterer of the prototypes.
    weights : sequence of float, optional
        The w_na (Fig. 5a) and w_an (Fig. 5b) values; 21 from 0 to 1 by default.
    n_corruption_seeds : int, optional
        Corruptions averaged in Fig. 5b (50 by default).
    corruption_probability : float, optional
        Fig. 5b's probability (0.4).
    table_weight : float, optional
        w_an = w_na of Tables VI and VII (0.2).
    table_v_folds : int or None
        Folds of Table V's cross-validation of the learning part (None: none).
    games : list of dict, optional
        Table VIII's adjective sets (:func:`~.tables.game_rows`); the paper's by default.
    noun_order : callable, optional
        The order of tied nouns in Table VIII (``coconcepts guess``'s, when the command line
        runs this); the vocabulary's by default.
    model_seed : int, optional
        The co-learner's ``random_state``; by default a stream of its own drawn from ``seed``.
        The simulated main job passes ``seed`` itself, the seed ``coconcepts fit --seed``
        gives, so that ``fit --seed S`` then ``predict`` print the main job's s_comb.
    n_jobs : int
        joblib workers for the corruption seeds and the folds; the numbers do not depend on it.
    on_step : callable, optional
        Called with the name of each step (:data:`STEPS`) as it starts.

    Returns
    -------
    results : dict
        Every number of the report (JSON-ready).
    model : CoLearner
        The model learned from ``learn``.
    """
    weights = REPRODUCTION_DEFAULTS["weights"] if weights is None else [float(w) for w in weights]
    n_seeds = REPRODUCTION_DEFAULTS["n_corruption_seeds"] if n_corruption_seeds is None else n_corruption_seeds
    probability = (
        REPRODUCTION_DEFAULTS["corruption_probability"] if corruption_probability is None else corruption_probability
    )
    table_weight = REPRODUCTION_DEFAULTS["table_weight"] if table_weight is None else table_weight
    step = iter(STEPS)
    report_step = on_step or (lambda name: None)

    def advance() -> None:
        report_step(next(step))

    # Independent streams for the co-learner, the SVM and the corruptions of Fig. 5b.
    own_stream, _, corruption_seed = spawn_seeds(seed, 3)
    model_seed = own_stream if model_seed is None else model_seed
    # The SVM's seed is the one `coconcepts evaluate` gives its "SVM" row on a learn/test split
    # with the same seed: one SVM everywhere, the same numbers on the same features.
    baseline_seed = derived_seed(seed, "model", 0, "SVM")
    model_params = {"relevance": relevance, "w_an": table_weight, "w_na": table_weight}
    advance()
    model = _fit(learn, random_state=model_seed, **model_params)
    advance()
    baseline = quiet_fit(baseline_factory(baseline_seed), learn)

    advance()
    learn_perc = model.perceptual_scores(learn.features)
    table_v = {
        "s_perc": table_accuracies(*learn_perc, learn, model),
        "svm": table_accuracies(
            *(scores.to_numpy() for scores in scored_predictions(baseline, learn.features)),
            learn,
            model,
        ),
    }
    advance()
    if table_v_folds is not None:
        table_v["cv"] = cross_validated_learning_accuracy(
            learn,
            {"s_perc": lambda s: CoLearner(random_state=s, **model_params), "svm": baseline_factory},
            n_folds=table_v_folds,
            seed=derived_seed(seed, "table V"),
            n_jobs=n_jobs,
        )

    advance()
    noun_perc, adjective_perc = model.perceptual_scores(test.features)
    fig_5a = fig_5a_curve(model, test, weights)

    advance()
    per_seed, clean = fig_5b_curves(model, test, weights, probability, n_seeds, corruption_seed, n_jobs=n_jobs)

    advance()
    svm_test = table_accuracies(
        *(scores.to_numpy() for scores in scored_predictions(baseline, test.features)),
        test,
        model,
    )
    rgng_prototypes = cooccurrence_prototypes(
        model.cooccurrence_fractions_, method="rgng", random_state=derived_seed(seed, "Table II by RGNG")
    )
    results = {
        "settings": {
            "seed": seed,
            "model_seed": model_seed,
            "relevance": relevance,
            "weights": weights,
            "n_corruption_seeds": n_seeds,
            "corruption_probability": probability,
            "table_weight": table_weight,
            "tie_break": "s_perc",
            "spread": model.spread,
            "tie_order": "given" if noun_order is not None else "vocabulary",
            "n_learn": len(learn),
            "n_test": len(test),
            "n_learn_objects": int(learn.objects.nunique()),
            "n_test_objects": int(test.objects.nunique()),
            "n_features": int(learn.features.shape[1]),
            "nouns": list(model.vocabulary_.nouns),
            "axes": list(model.vocabulary_.axis_names),
        },
        "cooccurrence_counts": model.cooccurrence_counts_.astype(int).to_dict("index"),
        "cooccurrence_prototypes": model.cooccurrence_prototypes_.to_dict("index"),
        "cooccurrence_prototypes_rgng": rgng_prototypes.to_dict("index"),
        "table_v": table_v,
        "test_accuracy": {
            "s_perc": table_accuracies(noun_perc, adjective_perc, test, model),
            "s_comb": table_accuracies(
                *model.combined_scores(noun_perc, adjective_perc, w_an=table_weight, w_na=table_weight), test, model
            ),
            "svm": svm_test,
        },
        "test_makeup": learning_gaps(learn, test),
        "disagreement": disagreement(model, test),
        "perception_confidence": chosen_pole_confidence(model, test),
        "fig_5a": fig_5a,
        "fig_5b": {
            "mean": per_seed.mean(axis=0).tolist(),
            "std": per_seed.std(axis=0).tolist(),
            "min": per_seed.min(axis=0).tolist(),
            "max": per_seed.max(axis=0).tolist(),
            "clean": clean,
        },
        "objects": _object_rows(model, baseline, test, table_weight),
        "table_viii": game_rows(model, paper_games() if games is None else games, noun_order=noun_order),
        "tables_iii_iv": prototype_summary(model),
    }
    if hasattr(baseline, "n_splits_"):  # a tuned baseline: its inner folds and choices, for departure (d)
        results["svm_config"] = {"n_splits": dict(baseline.n_splits_), "best_params": dict(baseline.best_params_)}
    return results, model
