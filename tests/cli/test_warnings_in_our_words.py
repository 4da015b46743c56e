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
