"""Checking estimators' parameters the scikit-learn way, once, with the project's own error.

Every estimator declares its parameters in a ``_parameter_constraints`` table (scikit-learn's
declarative validation: ``Interval``, ``StrOptions``, ``"boolean"``, ...), and its ``fit`` is
wrapped in :func:`fit_context`, which checks the table once when fitting starts (nested fits
inside it, the co-learner's classifiers, are not checked again) and turns scikit-learn's
``InvalidParameterError`` into :class:`~coconcepts.errors.ParameterError`, whose message names
the parameter (the command line prints it as it is).

The co-learner's, the prototype classifier's and RGNG's tables are written with the rules of
:mod:`.constraints` instead, checked by its scikit-learn-free checker (their ``_validate_params``,
which the fit context calls), so that a model file is read and checked without importing
scikit-learn; the evaluation's estimators use scikit-learn's rules, re-exported here.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from numbers import Integral, Real
from typing import TypeVar

import numpy as np
from sklearn.base import _fit_context
from sklearn.utils._param_validation import HasMethods, Interval, InvalidParameterError, Options, StrOptions

from ..errors import ParameterError
from ..parallel import one_thread

__all__ = [
    "RANDOM_STATE",
    "HasMethods",
    "Integral",
    "Interval",
    "Options",
    "Real",
    "StrOptions",
    "check_parameters",
    "fit_context",
]

#: What every ``random_state`` accepts: an int, None, a RandomState or a numpy Generator.
RANDOM_STATE = ["random_state", np.random.Generator]

F = TypeVar("F", bound=Callable)


def check_parameters(estimator) -> None:
    """Check ``estimator``'s parameters against its ``_parameter_constraints``.

    Raises
    ------
    ParameterError
        Naming the parameter, what it must be, and what it was.
    """
    try:
        estimator._validate_params()
    except InvalidParameterError as exc:
        raise ParameterError(str(exc)) from None


def fit_context(method: F) -> F:
    """Wrap a ``fit`` (or ``partial_fit``): parameters checked once, errors of our family, one BLAS thread.

    scikit-learn's ``_fit_context(prefer_skip_nested_validation=True)`` does the checking (and
    skips it on a ``partial_fit`` of a fitted estimator); this changes the error's class, and
    computes on one BLAS and OpenMP thread (:func:`coconcepts.parallel.one_thread`): numpy and
    scipy each bring an OpenBLAS of their own, and while one computes, the other's idle threads
    spin on the same cores. The matrices here are of objects by features, too small to gain
    from more threads: on CY101 (2 cores), ``CoLearnerCV`` of the ``axis-weights`` setting took
    9.6 s with two threads per library and 4.2 s with one.
    """
    validated = _fit_context(prefer_skip_nested_validation=True)(method)

    @functools.wraps(method)
    def wrapper(estimator, *args, **kwargs):
        try:
            with one_thread():
                return validated(estimator, *args, **kwargs)
        except InvalidParameterError as exc:
            raise ParameterError(str(exc)) from None

    return wrapper  # type: ignore[return-value]
