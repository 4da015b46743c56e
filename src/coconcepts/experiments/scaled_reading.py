"""Uncentred but unit-free readings of the features: probes of issue 25, not the main model.

The co-learner standardises each feature on the learning set (centre the mean, scale the
standard deviation; the report's departure (a)), and centring is what makes perception sure of
itself on the simulated world (``docs/world.md``, "What sets the confidence": the common pole of
an axis sits near zero and keeps few relevant features). The paper's reading
(:class:`~coconcepts.experiments.paper_reading.AsPerceivedCoLearner`, centre 0, scale 1) gives
the paper's confidence but loses the nouns, because the features keep their units (kPa beside
histogram shares) and Algorithm 1's pooled (mean, spread) clustering is set by the large-valued
ones. The readings here do not centre (centre 0, so a '+' is a feature consistently positive,
as the paper's) but divide each feature by a size taken from the learning set, so that no unit
sets the pooling:

* :class:`RmsCoLearner`: each feature's root mean square, sqrt(mean(x²)) (the uncentred
  analogue of the standard deviation);
* :class:`MeanAbsCoLearner`: each feature's mean absolute value;
* :class:`ModalityRmsCoLearner`: one scale per modality, the root mean square of all its
  features' values (each histogram keeps its bins' relative sizes);
* :class:`UnitGroupRmsCoLearner`: one scale per group of features of one quantity in one unit
  (:func:`unit_groups`: the dimensions, each histogram, the MFCC ranges, each fingertip's
  statistics in kPa and its variance in kPa², each joint's in radians and its variance);
* :class:`BlockRmsCoLearner`: one scale per histogram (its 20 bins' root mean square), every
  other feature its own root mean square (:func:`histogram_groups`): :class:`RmsCoLearner`
  with the histograms' bins kept in their relative sizes.

A scale of 0 (a feature, or a group, that is 0 on every learning object) is 1, as the
co-learner's own standardisation keeps a constant feature's scale 1. Each is a probe of
``benchmarks/calibrate_world.py --reading`` (``paper-rms``, ``paper-mean-abs``,
``paper-modality-rms``, ``paper-group-rms``, ``paper-block-rms``, and a hybrid of one of them);
:class:`RmsCoLearner`'s hybrid is also one of the report's two readings at the paper's
confidence (:mod:`.paper_confidence`). The main model and every default are unchanged. A
fitted model's ``center_`` (0) and ``scale_`` are saved as any co-learner's, so its model file
reads back as a :class:`~coconcepts.CoLearner` that predicts the same; ``partial_fit`` grows
the standardisation by the co-learner's own rule (mean and standard deviation), not by these.
"""

from __future__ import annotations

import numpy as np

from ..concepts.colearner import CoLearner
from .paper_reading import HISTOGRAM_PREFIXES

__all__ = [
    "SCALED_READINGS", "BlockRmsCoLearner", "MeanAbsCoLearner", "ModalityRmsCoLearner", "RmsCoLearner",
    "UnitGroupRmsCoLearner", "grouped_rms", "histogram_groups", "unit_groups",
]

#: The physical dimensions of the visual modality (metres).
DIMENSIONS = ("width", "height", "depth")


def _guarded(scale: np.ndarray) -> np.ndarray:
    """``scale`` with every scale of 0 (or below 1e-12) set to 1, as the co-learner keeps a constant feature's."""
    scale = np.asarray(scale, dtype=float).copy()
    scale[scale <= 1e-12] = 1.0
    return scale


def grouped_rms(X: np.ndarray, groups) -> np.ndarray:
    """Each feature's scale: the root mean square of all values of its group's features.

    Parameters
    ----------
    X : ndarray of shape (n_objects, n_features)
        The learning set's features.
    groups : sequence of hashable, length n_features
        Each feature's group.

    Returns
    -------
    ndarray of shape (n_features,)
        sqrt(mean(x²)) over every object and every feature of the group, the same for the
        group's features; 1 for a group that is 0 everywhere.

    Examples
    --------
    >>> X = np.array([[1.0, 3.0, 2.0], [1.0, 1.0, 0.0]])
    >>> grouped_rms(X, ["a", "a", "b"]).tolist()
    [1.7320508075688772, 1.7320508075688772, 1.4142135623730951]
    """
    X = np.asarray(X, dtype=float)
    groups = np.asarray(list(groups), dtype=object)
    if len(groups) != X.shape[1]:
        raise ValueError(f"{len(groups)} groups for {X.shape[1]} features")
    scale = np.empty(X.shape[1])
    for group in dict.fromkeys(groups):
        here = groups == group
        scale[here] = np.sqrt(np.mean(X[:, here] ** 2))
    return _guarded(scale)


def unit_groups(names, modalities) -> list[str]:
    """Each feature's group of one quantity in one unit (the features of :mod:`coconcepts.perception`).

    The physical dimensions (metres) are one group; each histogram of
    :data:`~coconcepts.experiments.paper_reading.HISTOGRAM_PREFIXES` (shares of the cloud's
    points) one; the MFCC ranges one; each fingertip's and each joint's statistics one (kPa or
    radians: range, min, max, mean, std), its variance another (the unit squared). Any other
    feature is a group of its own (so its scale is its own root mean square).

    Parameters
    ----------
    names : sequence of str
        The features' names (without the modality prefix).
    modalities : sequence of str
        Each feature's modality.

    Returns
    -------
    list of str
        One group name per feature, ``"<modality>:<group>"``.

    Examples
    --------
    >>> unit_groups(["width", "shape_index_03", "mfcc_02_range", "index_max", "index_variance", "joint_1_std", "z"],
    ...             ["visual", "visual", "audio", "haptic", "haptic", "proprioceptive", "other"])
    ['visual:dimensions', 'visual:shape_index', 'audio:mfcc', 'haptic:index', 'haptic:index_variance', \
'proprioceptive:joint_1', 'other:z']
    """
    out = []
    for name, modality in zip(map(str, names), map(str, modalities), strict=True):
        prefix = next((p for p in HISTOGRAM_PREFIXES if name.startswith(p)), None)
        if modality == "visual" and prefix is not None:
            group = prefix.rstrip("_")
        elif modality == "visual" and name in DIMENSIONS:
            group = "dimensions"
        elif modality == "audio" and name.startswith("mfcc_") and name.endswith("_range"):
            group = "mfcc"
        elif modality in ("haptic", "proprioceptive") and "_" in name:
            sensor, statistic = name.rsplit("_", 1)
            group = f"{sensor}_variance" if statistic == "variance" else sensor
        else:
            group = name
        out.append(f"{modality}:{group}")
    return out


def histogram_groups(names, modalities) -> list[str]:
    """Each feature's group: its histogram (:data:`~.paper_reading.HISTOGRAM_PREFIXES`), else itself.

    Examples
    --------
    >>> histogram_groups(["width", "shape_index_03", "shape_index_04", "index_max"], ["visual"] * 3 + ["haptic"])
    ['visual:width', 'visual:shape_index', 'visual:shape_index', 'haptic:index_max']
    """
    out = []
    for name, modality in zip(map(str, names), map(str, modalities), strict=True):
        prefix = next((p for p in HISTOGRAM_PREFIXES if name.startswith(p)), None)
        out.append(f"{modality}:{prefix.rstrip('_') if modality == 'visual' and prefix else name}")
    return out


class RmsCoLearner(CoLearner):
    """The co-learner on features divided by their root mean square, not centred (a probe).

    Centre 0 and scale sqrt(mean(x²)) of each feature over the learning set: the standard
    deviation's uncentred analogue, so every feature's values have a mean square of 1 and no
    unit sets Algorithm 1's pooled (mean, spread) clustering, while a feature consistently
    positive stays '+' as in the paper's reading.

    Examples
    --------
    >>> import pandas as pd
    >>> X = np.array([[1.0, 0.0], [1.0, 0.0], [3.0, 0.0], [3.0, 0.0]])
    >>> poles = pd.DataFrame({"hard-soft": ["hard", "soft", "hard", "soft"]})
    >>> model = RmsCoLearner(random_state=0).fit(X, ["box", "box", "cup", "cup"], poles)
    >>> model.center_.tolist(), model.scale_.round(4).tolist()
    ([0.0, 0.0], [2.2361, 1.0])
    """

    @staticmethod
    def _standardisation(X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return np.zeros(X.shape[1]), _guarded(np.sqrt(np.mean(np.square(X), axis=0)))


class MeanAbsCoLearner(CoLearner):
    """The co-learner on features divided by their mean absolute value, not centred (a probe).

    Centre 0 and scale mean(|x|) of each feature over the learning set: on positive features
    (every feature of :mod:`coconcepts.perception` but the joints' positions) each feature's
    learning mean becomes 1.

    Examples
    --------
    >>> import pandas as pd
    >>> X = np.array([[1.0, -2.0], [1.0, 2.0], [3.0, -2.0], [3.0, 2.0]])
    >>> poles = pd.DataFrame({"hard-soft": ["hard", "soft", "hard", "soft"]})
    >>> model = MeanAbsCoLearner(random_state=0).fit(X, ["box", "box", "cup", "cup"], poles)
    >>> model.center_.tolist(), model.scale_.tolist()
    ([0.0, 0.0], [2.0, 2.0])
    """

    @staticmethod
    def _standardisation(X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return np.zeros(X.shape[1]), _guarded(np.mean(np.abs(X), axis=0))


class ModalityRmsCoLearner(CoLearner):
    """The co-learner on features divided by their modality's root mean square, not centred (a probe).

    Centre 0 and one scale per modality (``modalities`` of ``fit``; one for all if none is
    given): the root mean square of all that modality's values over the learning set
    (:func:`grouped_rms`). Within a modality the features keep their relative sizes (a
    histogram's bins, a fingertip's kPa beside its kPa²); between modalities no unit wins.

    Examples
    --------
    >>> import pandas as pd
    >>> X = np.array([[1.0, 3.0, 2.0], [1.0, 1.0, 0.0], [1.0, 3.0, 2.0], [1.0, 1.0, 0.0]])
    >>> poles = pd.DataFrame({"hard-soft": ["hard", "soft", "hard", "soft"]})
    >>> model = ModalityRmsCoLearner(random_state=0).fit(X, ["box", "box", "cup", "cup"], poles,
    ...                                                  modalities=["visual", "visual", "audio"])
    >>> model.center_.tolist(), model.scale_.round(4).tolist()
    ([0.0, 0.0, 0.0], [1.7321, 1.7321, 1.4142])
    """

    def _standardisation(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        # fit sets modalities_ before it standardises
        return np.zeros(X.shape[1]), grouped_rms(X, self.modalities_)


class UnitGroupRmsCoLearner(CoLearner):
    """The co-learner on features divided by their unit group's root mean square, not centred (a probe).

    Centre 0 and one scale per group of :func:`unit_groups` (one quantity in one unit: the
    dimensions, each histogram, the MFCC ranges, each fingertip's or joint's statistics, each
    variance), the root mean square of all the group's values over the learning set
    (:func:`grouped_rms`): each histogram keeps its bins' relative sizes, and no unit (kPa, kPa²,
    radians, shares) sets the pooled clustering.

    Examples
    --------
    >>> import pandas as pd
    >>> X = pd.DataFrame({"index_max": [3.0, 1.0, 3.0, 1.0], "index_min": [1.0, 1.0, 1.0, 1.0],
    ...                   "index_variance": [2.0, 0.0, 2.0, 0.0]})
    >>> poles = pd.DataFrame({"hard-soft": ["hard", "soft", "hard", "soft"]})
    >>> model = UnitGroupRmsCoLearner(random_state=0).fit(X, ["box", "box", "cup", "cup"], poles,
    ...                                                   modalities=["haptic"] * 3)
    >>> model.center_.tolist(), model.scale_.round(4).tolist()
    ([0.0, 0.0, 0.0], [1.7321, 1.7321, 1.4142])
    """

    def _standardisation(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        # fit sets feature_names_in_ and modalities_ before it standardises
        return np.zeros(X.shape[1]), grouped_rms(X, unit_groups(self.feature_names_in_, self.modalities_))


class BlockRmsCoLearner(CoLearner):
    """The co-learner on features divided by their histogram's or their own root mean square, not centred.

    Centre 0; each histogram's 20 bins share one scale, the root mean square of all their
    values over the learning set, and every other feature has its own (:func:`histogram_groups`,
    :func:`grouped_rms`): a probe between :class:`RmsCoLearner` and :class:`UnitGroupRmsCoLearner`
    that keeps only the histograms' bins in their relative sizes.

    Examples
    --------
    >>> import pandas as pd
    >>> X = pd.DataFrame({"shape_index_00": [3.0, 1.0, 3.0, 1.0], "shape_index_01": [1.0, 1.0, 1.0, 1.0],
    ...                   "width": [2.0, 0.0, 2.0, 0.0]})
    >>> poles = pd.DataFrame({"hard-soft": ["hard", "soft", "hard", "soft"]})
    >>> model = BlockRmsCoLearner(random_state=0).fit(X, ["box", "box", "cup", "cup"], poles,
    ...                                               modalities=["visual"] * 3)
    >>> model.center_.tolist(), model.scale_.round(4).tolist()
    ([0.0, 0.0, 0.0], [1.7321, 1.7321, 1.4142])
    """

    def _standardisation(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        # fit sets feature_names_in_ and modalities_ before it standardises
        return np.zeros(X.shape[1]), grouped_rms(X, histogram_groups(self.feature_names_in_, self.modalities_))


#: The readings of ``benchmarks/calibrate_world.py --reading`` this module adds: name -> co-learner.
SCALED_READINGS: dict[str, type[CoLearner]] = {
    "paper-rms": RmsCoLearner,
    "paper-mean-abs": MeanAbsCoLearner,
    "paper-modality-rms": ModalityRmsCoLearner,
    "paper-group-rms": UnitGroupRmsCoLearner,
    "paper-block-rms": BlockRmsCoLearner,
}
