"""Table V cross-validated: s_perc and the SVM scored on learning objects they did not learn from.

The paper's Table V is "accuracy on the training set" and says the SVM was trained "with 5-fold
cross-validation", which leaves open whether its 90% / 88% are the fitted models' own-data
accuracy or cross-validated. :func:`cross_validated_learning_accuracy` gives the second reading
beside the first: the learning part is cut into grouped folds (by object, stratified by noun:
:func:`~coconcepts.evaluation.splits.grouped_splits`), each fold's objects are predicted by the
co-learner and the SVM fitted on the other folds, and every learning object is scored once.
"""

from __future__ import annotations

import inspect
import warnings
from collections.abc import Callable

import numpy as np
from joblib import Parallel, delayed

from ..data.table import FeatureTable
from ..errors import DataError
from ..evaluation.scoring import accuracies, scored_predictions
from ..evaluation.splits import grouped_splits
from ..parallel import one_thread
from ..seeds import derived_seed

__all__ = ["cross_validated_learning_accuracy", "quiet_fit"]


def quiet_fit(model, table: FeatureTable):
    """``model.fit`` on a table as ``coconcepts evaluate`` fits it, without one needless warning.

    A model whose ``fit`` takes ``groups`` (a baseline's inner folds) is given the object of each
    row, as ``evaluate`` gives it, so that the same table gives the same model in both. With 20
    nouns of 2-4 learning objects each (CY101), scikit-learn warns that the noun target "could
    represent a regression problem"; it is a classification with small classes, known and
    reported, so the warning is silenced here and nowhere else.
    """
    takes_groups = "groups" in inspect.signature(model.fit).parameters
    extra = {"groups": table.objects.to_numpy().astype(str)} if takes_groups else {}
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="The number of unique classes is greater than 50%")
        return model.fit(table.features, table.nouns.to_numpy(), table.poles, modalities=table.modalities, **extra)


def _scores(model, table: FeatureTable, nouns: list[str]) -> tuple[np.ndarray, np.ndarray]:
    noun_scores, adjective_scores = scored_predictions(model, table.features, combined=False)
    return noun_scores.reindex(columns=nouns, fill_value=0.0).to_numpy(), adjective_scores.to_numpy()


def _one_fold(k: int, learn: FeatureTable, train: np.ndarray, held_out: np.ndarray, make_models, nouns, seed):
    in_part = np.zeros(len(learn), dtype=bool)
    in_part[train] = True
    part, test = learn.subset(in_part), learn.subset(~in_part)
    try:
        part.check_learnable()
    except DataError as exc:
        # "fold 2's learning part: the pole 'rigid' has no learning example", as a file's errors read.
        raise DataError(f"Table V's cross-validation, fold {k + 1}'s learning part: {exc.message}") from None
    out = {}
    with one_thread():
        for name, make in make_models.items():
            model = quiet_fit(make(derived_seed(seed, "table V fold", k, name)), part)
            out[name] = _scores(model, test, nouns)
    return held_out, out


def cross_validated_learning_accuracy(
    learn: FeatureTable,
    make_models: dict[str, Callable[[int], object]],
    *,
    n_folds: int = 5,
    seed: int = 0,
    n_jobs: int = 1,
) -> dict:
    """Accuracy of each model on the learning objects, each predicted by a fit without its fold.

    Parameters
    ----------
    learn : FeatureTable
        The learning part.
    make_models : dict of str to callable
        ``name -> make(seed)``, an unfitted model with ``fit``, ``predict_nouns`` and
        ``predict_adjectives`` (``"s_perc"``: the co-learner, read with ``combined=False``;
        ``"svm"``: the baseline).
    n_folds : int
        Grouped folds of the learning part (the paper's 5).
    seed : int
        Seeds the folds and every model (a stream per (fold, model)).
    n_jobs : int
        joblib workers over the folds; the numbers do not depend on it.

    Returns
    -------
    dict
        ``n_folds``, and per model name the accuracies (as
        :func:`~coconcepts.evaluation.scoring.accuracies`) over all learning objects.

    Raises
    ------
    DataError
        If a fold leaves a noun or a pole without a learning example.
    """
    vocabulary = learn.vocabulary()
    nouns = list(vocabulary.nouns)
    splits = grouped_splits(
        learn.nouns.to_numpy(), learn.objects.to_numpy(), n_folds, random_state=derived_seed(seed, "table V folds")
    )
    results = Parallel(n_jobs=n_jobs)(
        delayed(_one_fold)(k, learn, train, held_out, make_models, nouns, seed)
        for k, (train, held_out) in enumerate(splits)
    )
    n_adjectives = len(vocabulary.adjectives)
    out: dict = {"n_folds": len(splits)}
    for name in make_models:
        noun_scores = np.zeros((len(learn), len(nouns)))
        adjective_scores = np.zeros((len(learn), n_adjectives))
        for held_out, scored in results:
            noun_scores[held_out], adjective_scores[held_out] = scored[name]
        out[name] = accuracies(
            noun_scores,
            adjective_scores,
            vocabulary,
            learn.nouns.tolist(),
            learn.poles,
            learn.objects.to_numpy(),
        )
    return out
