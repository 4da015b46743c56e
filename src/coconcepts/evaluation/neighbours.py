"""The kNN baseline: k never more than the objects a model of the search learns from.

scikit-learn's ``KNeighborsClassifier`` fits with any k and only refuses at ``predict`` when k
exceeds the rows it learned (``Expected n_neighbors <= n_samples_fit``). An axis known for
few objects (CY101 cut to a third of its nouns: 3 learning objects of one axis in a fold of 2)
then made ``evaluate`` stop with that error, the grid's first k, 5, taken where no inner fold
could be dealt. Here each target's grid keeps the k that its smallest inner learning part (or,
without inner folds, its own rows) can answer with, and k = that size where none can. Where
every k of the grid fits, the grid and the choice are unchanged.
"""

from __future__ import annotations

import numpy as np

from .baselines import TunedBaseline, cv_splits

__all__ = ["NeighboursBaseline"]

#: The grid's parameter that may not exceed the rows a model learns from.
NEIGHBOURS = "model__n_neighbors"


class NeighboursBaseline(TunedBaseline):
    """:class:`~.baselines.TunedBaseline` of a ``KNeighborsClassifier``, its k capped by the rows.

    Examples
    --------
    Three objects of one axis, and the grid's k of 5 and 7 left out for it:

    >>> import pandas as pd
    >>> from sklearn.neighbors import KNeighborsClassifier
    >>> X = np.arange(8.0)[:, None]
    >>> adjectives = pd.DataFrame({"hard-soft": ["hard", "hard", "soft"] + [None] * 5})
    >>> knn = NeighboursBaseline(KNeighborsClassifier(), param_grid={"n_neighbors": [5, 1, 3, 7]}, random_state=0)
    >>> knn.fit(X, ["box", "ball"] * 4, adjectives).best_params_["hard-soft"]
    {'n_neighbors': 1}
    """

    def _search(self, target, X, y, groups):
        n_splits = cv_splits(y, self.cv, groups)
        # The search's own folds (a target's are drawn from its own stream, the same each time).
        learning = [len(learn) for learn, _ in self._folds(target, y, groups, n_splits)] if n_splits >= 2 else []
        self._most = min(learning, default=len(y))
        return super()._search(target, X, y, groups)

    def _grid(self, target: str, X: np.ndarray) -> dict[str, list]:
        grid = super()._grid(target, X)
        if NEIGHBOURS in grid:
            grid[NEIGHBOURS] = [k for k in grid[NEIGHBOURS] if k <= self._most] or [self._most]
        return grid
