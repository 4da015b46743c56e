"""The paper's reading of the features: Algorithm 1 on the features as perceived, neither centred nor scaled.

The co-learner standardises every feature on the learning set (the report's departure (a)), so
its '+' means above the population and perception is surer of itself than the paper's. The
paper does not standardise: its '+' is a feature whose value is consistently positive.
``coconcepts reproduce --paper-reading`` fits the same co-learner (same seed, relevance and
weights) on the features as perception gave them, so that the report can show Tables III and
IV's '+', '-', '*' of both readings beside the paper's, and what the paper's reading does to
perception's confidence and to the test nouns (``docs/world.md`` measured it on five worlds).
Nothing else in the report changes: its every other number is the standardised model's.

:class:`HybridReading` is a probe of ``docs/world.md`` (``benchmarks/calibrate_world.py
--reading hybrid``), not the report's model: the nouns' prototypes of the standardised
co-learner and the adjectives' of an uncentred reading (the paper's, or one of
:mod:`.scaled_reading`), combined by Eqs. 4, 6 and 7 as one model's.
Every report on the simulated world measures its Figs. 5a and 5b and perception's confidence
(:func:`hybrid_figures`, :mod:`.paper_confidence`), on this world and on each further world of
``--seeds``.

:func:`in_icub_units` is another probe (``benchmarks/calibrate_world.py --reading paper-units``):
the features converted to the units the paper's pipeline would plausibly have given them (PCL's
histograms as counts of points, the arm's encoders in degrees, the fingertips in the taxels' whole
counts), so that the paper's reading pools them in those units, not ours. The paper names no unit;
each conversion is a stated choice of ``docs/world.md``, none the paper's.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..concepts.colearner import CoLearner
from ..data.table import FeatureTable
from .learning_cv import quiet_fit
from .report_departures import FLIP_AT_02
from .reproduction import fig_5a_curve, fig_5b_curves, table_accuracies
from .tables import chosen_pole_confidence, perception_figures, prototype_summary

__all__ = ["HISTOGRAM_PREFIXES", "AsPerceivedCoLearner", "HybridReading", "hybrid_figures", "in_icub_units",
           "paper_reading"]

#: The visual features that are histograms (shares of the cloud's points per bin, summing to 1 each).
HISTOGRAM_PREFIXES = ("normal_azimuth_", "normal_zenith_", "shape_index_")


class AsPerceivedCoLearner(CoLearner):
    """The co-learner on the features as perceived (centre 0, scale 1): the paper's reading.

    Its (mean, spread) points are in each feature's own units (kPa beside histogram shares),
    pooled as Algorithm 1 pools them; a relevant feature whose values are all positive is
    '+'. Its model file reads back as a :class:`~coconcepts.CoLearner` with that centre and
    scale, and predicts the same.

    Examples
    --------
    >>> import pandas as pd
    >>> X = np.array([[1.0, 5.0], [1.1, 5.2], [3.0, 5.1], [3.1, 4.9]])
    >>> poles = pd.DataFrame({"hard-soft": ["hard", "soft", "hard", "soft"]})
    >>> model = AsPerceivedCoLearner(random_state=0).fit(X, ["box", "box", "cup", "cup"], poles)
    >>> model.center_.tolist(), model.scale_.tolist()
    ([0.0, 0.0], [1.0, 1.0])
    """

    @staticmethod
    def _standardisation(X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return np.zeros(X.shape[1]), np.ones(X.shape[1])


def in_icub_units(
    table: FeatureTable, points, *, degrees: bool = True, tactile_scale: float = 1.0, length_scale: float = 1.0,
) -> FeatureTable:
    """``table`` with its features in other units: a probe of the paper's reading (``docs/world.md``).

    Parameters
    ----------
    table : FeatureTable
        The 100 features as :mod:`coconcepts.perception` names them.
    points : float or array-like of shape (n_rows,)
        Each row's number of cloud points (or one number for all): every histogram bin
        (:data:`HISTOGRAM_PREFIXES`) is multiplied by it, so that each histogram sums to it (counts).
    degrees : bool
        The proprioceptive features from radians to degrees: each statistic times 180/pi, the
        variance times (180/pi)².
    tactile_scale : float
        The haptic features' unit per kPa (e.g. the taxels' counts per kPa); the variance by its square.
    length_scale : float
        The physical dimensions' unit per metre (1000: millimetres).

    Returns
    -------
    FeatureTable
        The same table, its other columns (audio, anything unnamed above) untouched.

    Examples
    --------
    >>> from coconcepts.data.table import FeatureTable
    >>> import pandas as pd
    >>> features = pd.DataFrame({"shape_index_00": [0.25], "joint_0_variance": [1.0], "mfcc_00_range": [3.0]})
    >>> table = FeatureTable(features, ("visual", "proprioceptive", "audio"), pd.Series(["a"]), pd.Series(["box"]),
    ...                      pd.DataFrame(index=features.index), pd.DataFrame(index=features.index))
    >>> in_icub_units(table, 2000).features.round(1).to_numpy().tolist()
    [[500.0, 3282.8, 3.0]]
    """
    features = table.features.astype(float).copy()
    points = np.broadcast_to(np.asarray(points, dtype=float), (len(features),))
    scales = {"proprioceptive": 180 / np.pi if degrees else 1.0, "haptic": tactile_scale}
    for name, modality in zip(features.columns, table.modalities, strict=True):
        if modality == "visual" and str(name).startswith(HISTOGRAM_PREFIXES):
            features[name] = features[name].to_numpy() * points
        elif modality == "visual" and name in ("width", "height", "depth"):
            features[name] *= length_scale
        elif modality in scales:
            features[name] *= scales[modality] ** (2 if str(name).endswith("_variance") else 1)
    return dataclasses.replace(table, features=features)


class HybridReading:
    """Nouns on the standardised features, adjectives on the features as perceived: a probe.

    Two co-learners of the same parameters and seed fitted on the same learning table: the
    standardised :class:`~coconcepts.CoLearner` gives s_perc of the nouns (Eq. 5), the
    :class:`AsPerceivedCoLearner` s_perc of the adjectives (Eq. 8). Both draw the same seeds
    for Table II from the same Table I, so they share the co-occurrence; :meth:`combined_scores`
    is the standardised model's (Eqs. 4, 6, 7), on those two perceptual scores.

    Parameters
    ----------
    standardised : CoLearner
    as_perceived : CoLearner
        Fitted on the same table with the same parameters, on uncentred features: the paper's
        reading (:class:`AsPerceivedCoLearner`) or one of
        :mod:`~coconcepts.experiments.scaled_reading` (``RmsCoLearner``: the paper's reading
        without its units).

    Raises
    ------
    ValueError
        If the two do not share vocabulary, Table II and weights.
    """

    def __init__(self, standardised: CoLearner, as_perceived: CoLearner) -> None:
        same = (standardised.vocabulary_ == as_perceived.vocabulary_
                and standardised.cooccurrence_prototypes_.equals(as_perceived.cooccurrence_prototypes_)
                and standardised.get_params() == as_perceived.get_params())
        if not same:
            raise ValueError("the two readings differ in vocabulary, Table II or parameters")
        self.standardised, self.as_perceived = standardised, as_perceived

    @classmethod
    def fit(cls, learn: FeatureTable, reading: type[CoLearner] | None = None, **params) -> HybridReading:
        """Both co-learners of ``params`` fitted on ``learn`` (as :func:`~.learning_cv.quiet_fit` fits),
        the adjectives' of ``reading`` (default :class:`AsPerceivedCoLearner`)."""
        reading = AsPerceivedCoLearner if reading is None else reading
        return cls(quiet_fit(CoLearner(**params), learn), quiet_fit(reading(**params), learn))

    @property
    def vocabulary_(self):
        return self.standardised.vocabulary_

    def perceptual_scores(self, X) -> tuple[np.ndarray, np.ndarray]:
        """s_perc of the nouns (the standardised model's) and of the adjectives (the paper's reading's)."""
        return self.standardised.perceptual_scores(X)[0], self.as_perceived.perceptual_scores(X)[1]

    def combined_scores(self, noun_perceptual, adjective_perceptual, **weights) -> tuple[np.ndarray, np.ndarray]:
        """s_comb (Eqs. 4, 6, 7) of :meth:`~coconcepts.CoLearner.combined_scores`, on the given scores."""
        return self.standardised.combined_scores(noun_perceptual, adjective_perceptual, **weights)


def hybrid_figures(
    standardised: CoLearner, test: FeatureTable, weights, *, learn: FeatureTable | None = None,
    as_perceived: CoLearner | None = None, corruptions: dict | None = None, reading: type[CoLearner] | None = None,
) -> dict:
    """Figs. 5a and 5b of :class:`HybridReading` and its perception's confidence on ``test``.

    ``standardised`` is a fitted co-learner; ``as_perceived`` the adjectives' reading fitted with
    its parameters on the same table (if None, ``reading``, by default :class:`AsPerceivedCoLearner`,
    fitted on ``learn``). Returns ``"fig_5a"``, the
    test adjectives' accuracy (every known (object, axis) pair, as ``evaluate`` scores them)
    at w_an = 0 and each w_na of ``weights``, ties of s_comb broken by s_perc as the report's
    Fig. 5a (:func:`~.reproduction.fig_5a_curve`), and :func:`~.tables.perception_figures`.
    With ``corruptions`` (``probability``, ``n_seeds``, ``seed`` and ``n_jobs`` of
    :func:`~.reproduction.fig_5b_curves`: the main model's, so that both readings' nouns are
    corrupted alike) it adds ``"fig_5b"``, the mean over the corruptions of the corrupted test
    nouns' accuracy at each w_an (the adjectives fed to Eq. 4 those of ``as_perceived``).
    """
    if as_perceived is None:
        reading = AsPerceivedCoLearner if reading is None else reading
        as_perceived = quiet_fit(reading(**standardised.get_params()), learn)
    hybrid = HybridReading(standardised, as_perceived)
    out = {"fig_5a": [p["overall"] for p in fig_5a_curve(hybrid, test, weights)]}
    if corruptions is not None:
        c = corruptions
        per_seed, _ = fig_5b_curves(hybrid, test, weights, c["probability"], c["n_seeds"], c["seed"],
                                    n_jobs=c.get("n_jobs", 1))
        out["fig_5b"] = per_seed.mean(axis=0).tolist()
    return out | perception_figures(hybrid, test)


def paper_reading(
    learn: FeatureTable, test: FeatureTable, *, relevance: str = "rgng", table_weight: float = 0.2, random_state=0,
    model: AsPerceivedCoLearner | None = None,
) -> dict:
    """Tables III/IV, the test s_perc and perception's confidence of the co-learner on unstandardised features.

    Parameters
    ----------
    learn, test : FeatureTable
        The main job's learning and test parts.
    relevance : str
        The relevance rule (as the main model's).
    table_weight : float
        w_an and w_na (as the main model's; s_perc does not depend on them).
    random_state : int
        The co-learner's seed: the main model's, so that the two readings differ in the
        features only.
    model : AsPerceivedCoLearner, optional
        This reading already fitted on ``learn`` with these parameters (the report's hybrid
        reading fits it too); None: fitted here.

    Returns
    -------
    dict
        ``tables_iii_iv`` (:func:`~.tables.prototype_summary` of this model), ``feature_size``
        (per modality, the median over its features of the learning set's |mean|), ``test_s_perc``
        (nouns, per axis and overall, as the report's test table) and ``confidence``: the
        median s_perc of the chosen pole over the test pairs, the share below 62.5% and the
        number of pairs.
    """
    if model is None:
        model = quiet_fit(
            AsPerceivedCoLearner(relevance=relevance, w_an=table_weight, w_na=table_weight, random_state=random_state),
            learn,
        )
    noun_perc, adjective_perc = model.perceptual_scores(test.features)
    confidence = np.asarray(chosen_pole_confidence(model, test), dtype=float)
    summary = prototype_summary(model)
    summary["strings"] = None  # the counts are what the report compares; the strings are the main model's
    modalities = np.asarray(learn.modalities)
    size = np.abs(learn.features.to_numpy(dtype=float).mean(axis=0))
    out = {
        "tables_iii_iv": summary,
        # Why a modality keeps few relevant features when the points are pooled in the features' own units.
        "feature_size": {str(m): float(np.median(size[modalities == m])) for m in dict.fromkeys(modalities)},
        "test_s_perc": table_accuracies(noun_perc, adjective_perc, test, model),
        "confidence": {
            "median": float(np.median(confidence)) if len(confidence) else None,
            "below_flip": float(np.mean(confidence < FLIP_AT_02)) if len(confidence) else None,
            "pairs": len(confidence),
        },
    }
    return out
