"""The baselines a careful user of scikit-learn would try on small, wide data, by short name.

Every one is a :class:`~.baselines.TunedBaseline`: standardisation fitted per fold inside a
pipeline, its hyper-parameters chosen by inner grouped cross-validation on the learning part
only (balanced accuracy), scored by its own ``predict``. ``coconcepts evaluate --baselines``
takes these names; :data:`DEFAULT_BASELINES` are those that finish within a few minutes on
CY101 (100 objects x 4318 features, 10 folds) on 2 cores: all but ``forest``
(``benchmarks/README.md`` has the times). Grids list the estimator's default first, so that a tie keeps it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from ..errors import ParameterError
from .baselines import SVMBaseline, TunedBaseline
from .neighbours import NeighboursBaseline

__all__ = ["BASELINES", "DEFAULT_BASELINES", "Baseline", "make_baseline", "resolve_baselines"]


def _svm(random_state) -> SVMBaseline:
    return SVMBaseline(random_state=random_state)


def _logreg(random_state) -> TunedBaseline:
    from sklearn.linear_model import LogisticRegression

    return TunedBaseline(
        LogisticRegression(max_iter=2000), param_grid={"C": [1.0, 0.01, 0.1, 10.0]}, random_state=random_state
    )


def _lda(random_state) -> TunedBaseline:
    from .shrinkage_lda import ShrinkageLDA

    # Ledoit-Wolf chooses the shrinkage itself: nothing to cross-validate.
    return TunedBaseline(ShrinkageLDA(), random_state=random_state)


def _knn(random_state) -> TunedBaseline:
    from sklearn.neighbors import KNeighborsClassifier

    return NeighboursBaseline(
        KNeighborsClassifier(), param_grid={"n_neighbors": [5, 1, 3, 7], "weights": ["uniform", "distance"]},
        random_state=random_state,
    )


def _nc(random_state) -> TunedBaseline:
    from sklearn.neighbors import NearestCentroid

    return TunedBaseline(
        NearestCentroid(), param_grid={"shrink_threshold": [None, 0.1, 0.5, 1.0, 2.0]}, random_state=random_state
    )


def _gnb(random_state) -> TunedBaseline:
    from sklearn.naive_bayes import GaussianNB

    return TunedBaseline(
        GaussianNB(), param_grid={"var_smoothing": [1e-9, 1e-6, 1e-3, 1e-1]}, random_state=random_state
    )


def _forest(random_state) -> TunedBaseline:
    from sklearn.ensemble import ExtraTreesClassifier

    return TunedBaseline(
        ExtraTreesClassifier(n_estimators=300, n_jobs=1),
        param_grid={"max_features": ["sqrt", 0.05, 0.2]},
        random_state=random_state,
    )


@dataclass(frozen=True)
class Baseline:
    """A named baseline: its short name, its row's name in the results, a factory of the seed.

    What each row runs: ``svm`` an RBF SVC (C in 1, 0.1, 10, 100; gamma in 1, 0.1, 10 times
    1 / n_features); ``logreg`` L2 logistic regression (C in 1, 0.01, 0.1, 10); ``lda``
    :class:`~.shrinkage_lda.ShrinkageLDA` (scikit-learn's lsqr / Ledoit-Wolf LDA, in the dual);
    ``knn`` k nearest neighbours (k in 5, 1, 3, 7, uniform or distance weights); ``nc``
    scikit-learn's NearestCentroid (shrink_threshold in none, 0.1, 0.5, 1, 2); ``gnb``
    GaussianNB (var_smoothing in 1e-9 ... 1e-1); ``forest`` extra trees (300 trees,
    max_features in sqrt, 5 %, 20 %).
    """

    key: str
    name: str
    make: Callable[[object], TunedBaseline]


#: Every baseline by its short name, in the order the rows are printed.
BASELINES = {
    b.key: b
    for b in (
        Baseline("svm", "SVM", _svm),
        Baseline("logreg", "logistic regression", _logreg),
        Baseline("lda", "shrinkage LDA", _lda),
        Baseline("knn", "kNN", _knn),
        Baseline("nc", "NearestCentroid", _nc),
        Baseline("gnb", "GaussianNB", _gnb),
        Baseline("forest", "extra trees", _forest),
    )
}
#: The baselines ``coconcepts evaluate`` runs unless told: every one but the tree ensemble,
#: which alone costs about 20 CPU-minutes of a 10-fold run on CY101 (the others together 15;
#: ``benchmarks/README.md``), and which is not the strongest there.
DEFAULT_BASELINES = tuple(key for key in BASELINES if key != "forest")


def resolve_baselines(names) -> list[Baseline]:
    """The baselines of a list of short names or a comma-separated string (``"svm,lda"``).

    Examples
    --------
    >>> [b.key for b in resolve_baselines("svm, lda")]
    ['svm', 'lda']
    """
    if isinstance(names, str):
        names = [name.strip() for name in names.split(",") if name.strip()]
    resolved = []
    for name in names:
        if name not in BASELINES:
            raise ParameterError(f"unknown baseline {name!r}; choose among {', '.join(BASELINES)}")
        if BASELINES[name] in resolved:
            raise ParameterError(f"the baseline {name!r} is listed twice")
        resolved.append(BASELINES[name])
    return resolved


def make_baseline(key: str, random_state=None) -> TunedBaseline:
    """A fresh, unfitted baseline by its short name."""
    return resolve_baselines([key])[0].make(random_state)
