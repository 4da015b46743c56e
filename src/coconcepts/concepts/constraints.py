"""Parameter constraints the scikit-learn way, without scikit-learn: what fitting and loading check.

The estimators declare their parameters in a ``_parameter_constraints`` table, as scikit-learn
asks (``Interval``, ``StrOptions``, ``"boolean"``, ``"random_state"``, ``None``, a type, ...).
The tables are written with the classes of this module, and checked by
:func:`validate_parameter_constraints` here, both when fitting starts (the estimators'
``_validate_params``, which scikit-learn's fit context calls) and when a model file is read
(:func:`check_parameters`): one table and one checker for both, and reading a model imports no
scikit-learn (issue 27: a one-shot answer in a fraction of a second).

What is checked, and the messages, are scikit-learn's own (``sklearn.utils._param_validation``,
1.9): "The 'w_an' parameter of CoLearner must be a float in the range [0.0, 1.0]. Got 2 instead."
``tests/concepts/test_constraints.py`` holds the two checkers to the same verdicts and words.
"""

from __future__ import annotations

import operator
from collections.abc import Mapping
from numbers import Integral, Real

import numpy as np

from ..errors import ParameterError

__all__ = [
    "RANDOM_STATE",
    "Integral",
    "Interval",
    "Options",
    "Real",
    "StrOptions",
    "ValidatedParams",
    "check_parameters",
    "constraint_of",
    "validate_parameter_constraints",
]


def _type_name(kind: type) -> str:
    if kind.__module__ == "builtins":
        return kind.__qualname__
    if kind is Real:
        return "float"
    if kind is Integral:
        return "int"
    return f"{kind.__module__}.{kind.__qualname__}"


class Interval:
    """Numbers of ``kind`` (``Integral`` or ``Real``) between ``left`` and ``right`` (None: unbounded).

    ``closed`` is ``"left"``, ``"right"``, ``"both"`` or ``"neither"``, as scikit-learn's.

    Examples
    --------
    >>> rule = Interval(Real, 0, 1, closed="both")
    >>> rule.is_satisfied_by(0.5), rule.is_satisfied_by(2), str(rule)
    (True, False, 'a float in the range [0.0, 1.0]')
    """

    def __init__(self, kind: type, left, right, *, closed: str) -> None:
        if kind not in (Integral, Real):
            raise ValueError(f"type must be numbers.Integral or numbers.Real, not {kind}")
        if closed not in ("left", "right", "both", "neither"):
            raise ValueError(f"closed must be 'left', 'right', 'both' or 'neither', not {closed!r}")
        self.type, self.left, self.right, self.closed = kind, left, right, closed

    def __contains__(self, value) -> bool:
        if not isinstance(value, Integral) and np.isnan(value):
            return False
        below = operator.lt if self.closed in ("left", "both") else operator.le
        above = operator.gt if self.closed in ("right", "both") else operator.ge
        left = -np.inf if self.left is None else self.left
        right = np.inf if self.right is None else self.right
        return not (below(value, left) or above(value, right))

    def is_satisfied_by(self, value) -> bool:
        return isinstance(value, self.type) and value in self

    def __str__(self) -> str:
        kind = "an int" if self.type is Integral else "a float"
        left = "-inf" if self.left is None else self.left
        right = "inf" if self.right is None else self.right
        if self.type is not Integral:  # 0 reads 0.0 for a float's range, as scikit-learn prints it
            left = float(left) if isinstance(self.left, Real) else left
            right = float(right) if isinstance(self.right, Real) else right
        opening = "[" if self.closed in ("left", "both") else "("
        closing = "]" if self.closed in ("right", "both") else ")"
        return f"{kind} in the range {opening}{left}, {right}{closing}"


class Options:
    """One of a finite set of values of a type.

    Examples
    --------
    >>> str(Options(int, {1}))
    'a int among {1}'
    """

    def __init__(self, kind: type, options) -> None:
        self.type, self.options = kind, options

    def is_satisfied_by(self, value) -> bool:
        return isinstance(value, self.type) and value in self.options

    def __str__(self) -> str:
        return f"a {_type_name(self.type)} among {{{', '.join(repr(o) for o in self.options)}}}"


class StrOptions(Options):
    """One of a finite set of strings.

    Examples
    --------
    >>> StrOptions({"std"}).is_satisfied_by("std"), str(StrOptions({"std"}))
    (True, "a str among {'std'}")
    """

    def __init__(self, options) -> None:
        super().__init__(str, options)


class _Of:
    """An instance of a type (the constraint a bare type stands for)."""

    def __init__(self, kind: type) -> None:
        self.type = kind

    def is_satisfied_by(self, value) -> bool:
        return isinstance(value, self.type)

    def __str__(self) -> str:
        return f"an instance of {_type_name(self.type)!r}"


class _Nothing:
    def is_satisfied_by(self, value) -> bool:
        return value is None

    def __str__(self) -> str:
        return "None"


class _Any:
    """Any of several constraints, printed as scikit-learn prints its compound ones."""

    def __init__(self, *parts) -> None:
        self.parts = parts

    def is_satisfied_by(self, value) -> bool:
        return any(part.is_satisfied_by(value) for part in self.parts)

    def __str__(self) -> str:
        return _either(self.parts)


class _ArrayLike:
    def is_satisfied_by(self, value) -> bool:
        # scikit-learn's _is_arraylike_not_scalar: a string is not an array.
        array_like = hasattr(value, "__len__") or hasattr(value, "shape") or hasattr(value, "__array__")
        return array_like and not np.isscalar(value)

    def __str__(self) -> str:
        return "an array-like"


def _either(parts) -> str:
    if len(parts) == 1:
        return str(parts[0])
    return f"{', '.join(str(p) for p in parts[:-1])} or {parts[-1]}"


#: What every ``random_state`` accepts: an int, None, a RandomState or a numpy Generator.
RANDOM_STATE = ["random_state", np.random.Generator]


def constraint_of(rule):
    """The constraint object a table's entry stands for (a string, None, a type, or a constraint).

    Examples
    --------
    >>> str(constraint_of("boolean"))
    "an instance of 'bool' or an instance of 'numpy.bool'"
    """
    if rule is None:
        return _Nothing()
    if isinstance(rule, str):
        named = {
            "boolean": lambda: _Any(_Of(bool), _Of(np.bool_)),
            "random_state": lambda: _Any(
                Interval(Integral, 0, 2**32 - 1, closed="both"), _Of(np.random.RandomState), _Nothing()
            ),
            "array-like": _ArrayLike,
        }
        if rule not in named:
            raise ValueError(f"unknown constraint {rule!r}")
        return named[rule]()
    if isinstance(rule, type):
        return _Of(rule)
    if hasattr(rule, "is_satisfied_by"):
        return rule
    raise ValueError(f"unknown constraint {rule!r}")


def validate_parameter_constraints(constraints: Mapping[str, list], params: Mapping, caller_name: str) -> None:
    """Check every parameter of ``params`` that ``constraints`` names against its rules (any one may hold).

    Raises
    ------
    ParameterError
        "The '<name>' parameter of <caller_name> must be <rules>. Got <value> instead."

    Examples
    --------
    >>> validate_parameter_constraints({"w": [Interval(Real, 0, 1, closed="both")]}, {"w": 2}, "CoLearner")
    Traceback (most recent call last):
    ...
    coconcepts.errors.ParameterError: The 'w' parameter of CoLearner must be a float in the range [0.0, 1.0]. Got 2 ...
    """
    for name, value in params.items():
        if name not in constraints:
            continue
        rules = [constraint_of(rule) for rule in constraints[name]]
        if not any(rule.is_satisfied_by(value) for rule in rules):
            raise ParameterError(
                f"The {name!r} parameter of {caller_name} must be {_either(rules)}. Got {value!r} instead."
            )


def check_parameters(estimator) -> None:
    """Check ``estimator``'s parameters (``get_params``) against its ``_parameter_constraints``.

    Raises
    ------
    ParameterError
        Naming the parameter, what it must be, and what it was.
    """
    # A model read to answer only names the estimator it stands for, as the estimator would.
    name = getattr(estimator, "_estimator_name", type(estimator).__name__)
    validate_parameter_constraints(estimator._parameter_constraints, estimator.get_params(deep=False), name)


class ValidatedParams:
    """The ``_validate_params`` of scikit-learn's ``BaseEstimator``, with this module's checker (a mixin).

    scikit-learn's fit context calls it once when fitting starts; a loaded model's parameters go
    through the same :func:`check_parameters`.
    """

    def _validate_params(self) -> None:
        check_parameters(self)
