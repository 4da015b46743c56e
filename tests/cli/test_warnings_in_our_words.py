"""Other libraries' warnings that ``evaluate`` counts are printed once, in our words."""

from __future__ import annotations

import warnings

import numpy as np

from coconcepts.cli.evaluate import OUR_WORDS, in_our_words


def test_nearest_centroids_run_together_warning_is_said_in_our_words():
    # The message as scikit-learn writes it today (two sentences without a space between them),
    # so that a new wording of theirs shows here rather than as a raw line in evaluate's output.
    from sklearn.neighbors import NearestCentroid

    X = np.array([[0.0, 1.0], [0.5, 1.0], [3.0, 1.0], [3.5, 1.0]])  # the second feature: constant
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        NearestCentroid().fit(X, [0, 0, 1, 1])
    messages = [str(warning.message).splitlines()[0] for warning in caught]
    assert messages, "NearestCentroid no longer warns of a constant feature: take it out of OUR_WORDS"
    assert [in_our_words(message) for message in messages] == [OUR_WORDS[next(iter(OUR_WORDS))]] * len(messages)


def test_any_other_warning_comes_as_it_is_with_its_sentences_apart():
    assert in_our_words("lbfgs failed to converge (status=1).Increase the number") == (
        "lbfgs failed to converge (status=1). Increase the number"
    )
    assert in_our_words("version 1.2.3 of numpy.linalg") == "version 1.2.3 of numpy.linalg"


def test_a_grid_search_s_points_that_give_no_answer_are_said_in_our_words():
    # GridSearchCV's own messages when a grid point's model fails on an inner fold, as the
    # baselines' search falls back to it (NearestCentroid's NaN centroids on CY101's look table).
    from sklearn.base import BaseEstimator, ClassifierMixin
    from sklearn.model_selection import GridSearchCV

    class FailsAtOne(ClassifierMixin, BaseEstimator):
        def __init__(self, c=0):
            self.c = c

        def fit(self, X, y):
            self.classes_ = np.unique(y)
            return self

        def predict(self, X):
            if self.c == 1:
                raise ValueError("Input contains NaN.")
            return np.full(len(X), self.classes_[0])

    X, y = np.arange(12.0).reshape(6, 2), np.array([0, 1] * 3)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        GridSearchCV(FailsAtOne(), {"c": [0, 1]}, cv=2).fit(X, y)
    said = {in_our_words(str(warning.message).splitlines()[0]) for warning in caught}
    assert said == set(list(OUR_WORDS.values())[1:]), said
