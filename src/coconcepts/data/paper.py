"""The paper's own numbers (its tables, shipped with the package) and its learning-set labels."""

from __future__ import annotations

import functools
from importlib import resources

import pandas as pd

from .bounded_load import load_json
from .vocabulary import Vocabulary

__all__ = [
    "paper_tables",
    "paper_vocabulary",
    "table_i_counts",
    "table_i_labels",
    "table_ii_prototypes",
]


@functools.cache
def _tables_text() -> str:
    return resources.files("coconcepts.data").joinpath("paper_tables.json").read_text("utf-8")


def paper_tables() -> dict:
    """Every table of the paper as typed in from it (a fresh copy on every call).

    Read by the bounded reader as every JSON file is, although this one ships with the package.
    """
    return load_json(_tables_text())


def paper_vocabulary() -> Vocabulary:
    """box, cylinder, cup, ball; hard-soft, noisy-silent, tall-short, thin-thick, round-edgy."""
    tables = paper_tables()
    return Vocabulary.create(tables["nouns"], [f"{a}-{b}" for a, b in tables["axes"]])


def _noun_by_adjective(key: str) -> pd.DataFrame:
    vocabulary = paper_vocabulary()
    frame = pd.DataFrame(paper_tables()[key]).T
    frame = frame.loc[list(vocabulary.nouns), list(vocabulary.adjectives)]
    frame.index.name, frame.columns.name = "noun", "adjective"
    return frame


def table_i_counts() -> pd.DataFrame:
    """Table I: learning objects of each noun that carry each adjective."""
    return _noun_by_adjective("table_I_counts").astype(int)


def table_ii_prototypes() -> pd.DataFrame:
    """Table II: the co-occurrence prototypes, '+', '-' or '*'."""
    return _noun_by_adjective("table_II_prototypes")


def table_i_labels() -> pd.DataFrame:
    """20 learning objects whose noun–adjective counts are exactly Table I.

    Object k (0-based) of a noun with n objects takes an axis's first pole when k is below that
    pole's count; any assignment with Table I's margins gives the same co-occurrence.

    Returns
    -------
    DataFrame of shape (20, 1 + n_axes)
        Index ``box_01`` ..., column ``noun`` then one column per axis holding the pole.

    Examples
    --------
    >>> labels = table_i_labels()
    >>> len(labels), labels.loc["box_01", "round-edgy"]
    (20, 'edgy')
    """
    vocabulary = paper_vocabulary()
    counts = table_i_counts()
    per_noun = paper_tables()["learning_objects_per_noun"]
    rows = {}
    for noun in vocabulary.nouns:
        for k in range(per_noun[noun]):
            row = {"noun": noun}
            for axis in vocabulary.axes:
                row[axis.name] = axis.first if k < counts.loc[noun, axis.first] else axis.second
            rows[f"{noun}_{k + 1:02d}"] = row
    return pd.DataFrame.from_dict(rows, orient="index")
