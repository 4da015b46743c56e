"""What a loaded model must satisfy beyond its numbers being finite: the state checks of ``from_dict``.

A model file is plain data anyone can edit, so a loaded model is checked as strictly as fitting
would have made it: its parameters (the estimator's ``_parameter_constraints``, and here the
keys and bounds of ``relevance_params`` and ``cooccurrence_params``, which the table can only
say are dicts) and the invariants its state holds after any ``fit`` or ``partial_fit``: counts
are whole numbers, no pair of Table I counts more objects than its noun has, feature names are
distinct, the standardisation scale is one ``fit`` could have computed, the relevance centres
are as many as clusterings that could have made them. Each check raises a :class:`ValueError`
(:class:`~coconcepts.errors.ParameterError` for a parameter) naming what is wrong; the model
file reader adds the file's name.

Kept apart from :mod:`.colearner_state` and :mod:`.prototype_state`, which call it, so that
those stay about what is stored.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

from ..data.model_file import check_numbers
from ..data.table_io import MAX_FEATURE_MAGNITUDE
from ..errors import ParameterError
from .constraints import Integral, Interval, Real, StrOptions, validate_parameter_constraints
from .rgng.params import RGNG_CONSTRAINTS

__all__ = [
    "COOCCURRENCE_PARAMS",
    "MAX_CENTRES",
    "MEAN_BOUND",
    "RELEVANCE_PARAMS",
    "check_cooccurrence_counts",
    "check_params_dict",
    "check_relevance_params",
    "check_relevance_result",
    "check_standardization",
    "check_unique_names",
]

#: No mean (or deviation) of features within ±1e100, as fitting takes them, is larger (with
#: room for rounding).
MEAN_BOUND = 2 * MAX_FEATURE_MAGNITUDE
#: The most centres one clustering may have (RGNG's ``max_nodes`` is bounded by it too).
MAX_CENTRES = 100
#: Bounds on the loops a clusterer runs: a file cannot ask for a lesson that never ends.
_MAX_ITER = {"rgng": 1000, "kmeans": 10_000, "gmm": 10_000}
_MAX_INIT = 100
_FINITE = Interval(Real, -MAX_FEATURE_MAGNITUDE, MAX_FEATURE_MAGNITUDE, closed="both")
_THRESHOLD = {"threshold": [_FINITE]}


def _rgng_params() -> dict[str, list]:
    # The number of clusters and the seed are label_relevance's own to set.
    own = {k: v for k, v in RGNG_CONSTRAINTS.items() if k not in ("n_clusters", "random_state")}
    return own | {
        "max_nodes": [Interval(Integral, 2, MAX_CENTRES, closed="both")],
        "max_iter": [Interval(Integral, 1, _MAX_ITER["rgng"], closed="both")],
        "max_edge_age": [Interval(Integral, 1, 10**6, closed="both")],
    }


#: What ``relevance_params`` may hold for each relevance method, and within which bounds: the
#: clusterer's own parameters that ``label_relevance`` passes on (not those it sets itself, the
#: number of clusters and the seed), and ``threshold`` of the fallback (or the rule itself).
RELEVANCE_PARAMS: dict[str, dict[str, list]] = {
    "rgng": _THRESHOLD | _rgng_params(),
    "kmeans": _THRESHOLD | {
        "n_init": [Interval(Integral, 1, _MAX_INIT, closed="both"), StrOptions({"auto"})],
        "max_iter": [Interval(Integral, 1, _MAX_ITER["kmeans"], closed="both")],
        "tol": [Interval(Real, 0, 1e100, closed="both")],
        "algorithm": [StrOptions({"lloyd", "elkan"})],
        "init": [StrOptions({"k-means++", "random"})],
    },
    "gmm": _THRESHOLD | {
        "covariance_type": [StrOptions({"full", "tied", "diag", "spherical"})],
        "reg_covar": [Interval(Real, 0, 1e100, closed="both")],
        "max_iter": [Interval(Integral, 1, _MAX_ITER["gmm"], closed="both")],
        "n_init": [Interval(Integral, 1, _MAX_INIT, closed="both")],
        "tol": [Interval(Real, 0, 1e100, closed="both")],
        "init_params": [StrOptions({"kmeans", "k-means++", "random", "random_from_data"})],
    },
    "threshold": _THRESHOLD,
    "tscore": _THRESHOLD | {"top_k": [Interval(Integral, 1, None, closed="left")]},
    "fisher": _THRESHOLD | {"top_k": [Interval(Integral, 1, None, closed="left")]},
    # The share of the Mahalanobis decision the relevant features carry (issue 26).
    "decision": {"coverage": [Interval(Real, 0, 1, closed="right")]},
}
#: What ``cooccurrence_params`` may hold (the beta-binomial evidence's, whatever the method).
COOCCURRENCE_PARAMS: dict[str, list] = {
    "level": [Interval(Real, 0.5, 1, closed="neither")],
    "prior_strength": [Interval(Real, 0, 1e100, closed="right"), None],
}


def check_params_dict(name: str, params, constraints: Mapping[str, list], what: str) -> None:
    """``params`` (a dict or None) holds only keys of ``constraints``, each within its constraints.

    Raises
    ------
    ParameterError
        Naming ``name``, the key and what it must be.

    Examples
    --------
    >>> check_params_dict("cooccurrence_params", {"level": 0.9}, COOCCURRENCE_PARAMS, "the evidence")
    >>> check_params_dict("cooccurrence_params", {"evil": 1}, COOCCURRENCE_PARAMS, "the evidence")
    Traceback (most recent call last):
    ...
    coconcepts.errors.ParameterError: cooccurrence_params: unknown key 'evil' for the evidence (known: level, ...)
    """
    if params is None:
        return
    if not isinstance(params, dict):
        raise ParameterError(f"{name} must be a dict or None, not {type(params).__name__}")
    unknown = sorted(str(key) for key in params if key not in constraints)
    if unknown:
        known = ", ".join(constraints) or "none"
        raise ParameterError(f"{name}: unknown key {unknown[0]!r} for {what} (known: {known})")
    validate_parameter_constraints(constraints, params, caller_name=f"{name} of {what}")


def check_relevance_params(estimator) -> None:
    """``estimator.relevance_params`` fits its ``relevance`` method (:data:`RELEVANCE_PARAMS`).

    Raises
    ------
    ParameterError
        For an unknown key, a value out of bounds (``max_iter: 1e9``), or ``threshold`` and
        ``top_k`` given together.
    """
    method = estimator.relevance
    params = estimator.relevance_params
    check_params_dict("relevance_params", params, RELEVANCE_PARAMS.get(method, {}), f"relevance={method!r}")
    if params and "threshold" in params and "top_k" in params:
        raise ParameterError("relevance_params: give a threshold or top_k, not both")
    check_params_dict(
        "cooccurrence_params", getattr(estimator, "cooccurrence_params", None), COOCCURRENCE_PARAMS,
        "the co-occurrence evidence",
    )


def check_standardization(center, scale, n: int, name: str = "") -> tuple[np.ndarray, np.ndarray]:
    """A standardisation's ``center`` and ``scale`` as ``fit`` makes them.

    ``fit`` keeps a feature's deviation only above 1e-12 of its centre's size (at least 1e-12),
    and gives a constant feature scale 1; a smaller scale (1e-320, say) makes every standardised
    value infinite.

    Raises
    ------
    ValueError
        Naming the first feature whose scale no fit makes.
    """
    center = check_numbers(f"{name}center", center, (n,), bound=MEAN_BOUND)
    scale = check_numbers(f"{name}scale", scale, (n,), positive=True, bound=MEAN_BOUND)
    fitted = (scale > 1e-12 * np.maximum(np.abs(center), 1.0)) | (scale == 1.0)
    if not fitted.all():
        j = int(np.flatnonzero(~fitted)[0])
        raise ValueError(
            f"{name}scale of feature {j} is {scale[j]:.3g}, below 1e-12 of its centre's size: no fit makes that"
        )
    return center, scale


def check_unique_names(what: str, names) -> None:
    """Every name of ``names`` once (a feature read twice would be two columns of one name)."""
    seen: set[str] = set()
    for name in names:
        if not isinstance(name, str) or not name:
            raise ValueError(f"{what} must be non-empty strings, not {name!r}")
        if name in seen:
            raise ValueError(f"the {what} {name!r} occurs twice")
        seen.add(name)


def check_relevance_result(info, k: int, n: int) -> None:
    """The relevance labels are k rows of n of '+', '-', '*'; its centres as a fit could leave them.

    One clustering per (category group, feature block) at most, k x n in all; each clustering
    has at most :data:`MAX_CENTRES` finite (mean, spread) centres, each named '+', '-' or '*'.
    """
    if info.labels.shape != (k, n) or not np.isin(info.labels, ["+", "-", "*"]).all():
        raise ValueError(f"relevance labels must be {k} rows of {n} of '+', '-', '*'")
    if not isinstance(info.method, str) or not (info.fallback is None or isinstance(info.fallback, str)):
        raise ValueError("the relevance method and fallback must be text")
    if len(info.centres) != len(info.centre_labels) or len(info.centres) > max(k * n, 1):
        raise ValueError(
            f"{len(info.centres)} relevance clusterings with {len(info.centre_labels)} sets of names: "
            f"at most {k * n}, one set of names each"
        )
    for centres, names in zip(info.centres, info.centre_labels, strict=True):
        if centres.ndim != 2 or centres.shape[1] != 2 or not 1 <= len(centres) <= MAX_CENTRES:
            raise ValueError(
                f"relevance centres must be 1 to {MAX_CENTRES} (mean, spread) pairs, not of shape {centres.shape}"
            )
        check_numbers("relevance centres", centres, centres.shape, bound=1e100)
        if len(names) != len(centres) or not set(names) <= {"+", "-", "*"}:
            raise ValueError("every relevance centre is named '+', '-' or '*'")


def check_cooccurrence_counts(raw: pd.DataFrame, noun_classifier, vocabulary) -> pd.DataFrame:
    """Table I's counts read from a file, as whole numbers none of which exceeds its noun's objects.

    Parameters
    ----------
    raw : DataFrame of shape (n_nouns, n_adjectives)
        As read, nouns by adjectives.
    noun_classifier : PrototypeClassifier
        Fitted: its class counts are every noun's learning objects.
    vocabulary : Vocabulary

    Returns
    -------
    DataFrame of int
    """
    values = check_numbers("co-occurrence counts", raw.to_numpy(dtype=float), raw.shape, nonnegative=True, whole=True)
    counts = pd.DataFrame(values.astype(np.int64), index=raw.index, columns=raw.columns)
    noun_counts = pd.Series(noun_classifier.statistics_.counts, index=noun_classifier.classes_)
    for axis in vocabulary.axes:
        known = counts[axis.first] + counts[axis.second]
        over = known > noun_counts.reindex(counts.index).to_numpy()
        if over.any():
            noun = over.index[over.to_numpy()][0]
            raise ValueError(
                f"the co-occurrence counts give the noun {noun!r} {int(known[noun])} objects on {axis.name!r}, "
                f"more than its {int(noun_counts[noun])}"
            )
    return counts
