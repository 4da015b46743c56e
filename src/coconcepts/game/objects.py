"""The objects a game is about: rows of a feature table, or recordings folders, or both.

A :class:`Shelf` names its objects, gives each one's features named as the model's, says where they
came from (for the lessons file), and finds its point cloud when a recordings folder of the same
object is at hand (for pictures).
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np
import pandas as pd

from ..data.table import FeatureTable
from ..data.vocabulary import suggest
from ..errors import DataError, VocabularyError
from .describe import features_from_folder

__all__ = ["Shelf"]


def _recording_folders(root: Path) -> dict[str, Path]:
    """Object id (``object`` or ``object/trial`` as in meta.json, else the folder's name) to folder.

    meta.json is read within bounds (:func:`~coconcepts.data.recordings.recording_id`): one
    nested 100,000 deep must not exhaust the stack before the page starts.
    """
    from ..data.recordings import find_recordings, recording_id

    return {recording_id(folder): folder for folder in find_recordings(root)}


class Shelf:
    """The objects of a feature table and / or a folder of recordings folders.

    Parameters
    ----------
    model : CoLearner
        Fitted: the features are named as its ``feature_names_in_``.
    table : FeatureTable, optional
        Its rows are the objects (row ids: the object id, or ``object/trial``).
    recordings : path-like, optional
        A recordings folder, or a folder of them; without a table they are the objects, with one
        they give the table's objects their point clouds.
    """

    def __init__(self, model, *, table: FeatureTable | None = None, recordings=None) -> None:
        self.names = [str(n) for n in model.feature_names_in_]
        self.table = table
        self.folders = _recording_folders(Path(recordings)) if recordings is not None else {}
        if table is not None:
            self.ids = [str(i) for i in table.features.index]
        else:
            self.ids = list(self.folders)
        self._by_object = {}
        for name, folder in self.folders.items():
            self._by_object.setdefault(name.split("/", 1)[0], folder)
        self._features = lru_cache(maxsize=256)(self._read_features)

    def __len__(self) -> int:
        return len(self.ids)

    def check(self, object_id: str) -> str:
        """``object_id`` if it is on the shelf, else a :class:`VocabularyError` naming the nearest."""
        object_id = str(object_id).strip()
        if object_id in self.ids:
            return object_id
        if self.table is not None:
            rows = [i for i, o in zip(self.ids, self.table.objects.astype(str), strict=True) if o == object_id]
            if len(rows) == 1:
                return rows[0]
            if rows:
                raise VocabularyError(f"the object {object_id!r} has {len(rows)} rows; name one: {', '.join(rows[:5])}")
        close = suggest(object_id, self.ids)
        hint = f"; did you mean {' or '.join(repr(c) for c in close)}?" if close else ""
        raise VocabularyError(f"no object {object_id!r} here{hint}")

    def object_of(self, object_id: str) -> str:
        """The object id of a row (``box_01`` for ``box_01/2``)."""
        object_id = self.check(object_id)
        if self.table is not None:
            return str(self.table.objects.loc[object_id])
        return object_id.split("/", 1)[0]

    def label(self, object_id: str) -> dict:
        """The noun and poles the object's own table gives it (``{}`` without a table or labels).

        Kept with a lesson so that a lesson contradicting the table can be told
        (:mod:`coconcepts.game.disagreement`).
        """
        object_id = self.check(object_id)
        if self.table is None:
            return {}
        noun = self.table.nouns.loc[object_id]
        poles = {str(axis): str(pole) for axis, pole in self.table.poles.loc[object_id].items()
                 if pole is not None and not (isinstance(pole, float) and pole != pole)}
        return {"noun": None if noun is None or noun != noun else str(noun), "poles": poles}

    def features(self, object_id: str) -> pd.Series:
        """The object's features, named and ordered as the model's."""
        return self._features(self.check(object_id)).copy()

    def frame(self, ids=None) -> pd.DataFrame:
        """Features of many objects (default: all), one row each, indexed by id."""
        ids = self.ids if ids is None else list(ids)
        if self.table is not None:
            return self.table.features.loc[ids, self.names]
        return pd.DataFrame([self.features(i) for i in ids], index=ids)

    def _read_features(self, object_id: str) -> pd.Series:
        if self.table is not None:
            features = self.table.features.loc[object_id, self.names]
        else:
            raw = features_from_folder(self.folders[object_id])
            features = raw.set_axis([str(n).split(":", 1)[1] if ":" in str(n) else str(n) for n in raw.index])
            if sorted(features.index) != sorted(self.names):
                raise DataError(f"{self.folders[object_id]}: its features are not those the model was learned with")
            features = features.reindex(self.names)
        features = features.astype(float)
        features.name = object_id
        return features

    def source(self, object_id: str) -> str:
        """Where the object's features come from: ``table.csv#row`` or the recordings folder."""
        object_id = self.check(object_id)
        if self.table is not None:
            return f"{self.table.source or '<table>'}#{object_id}"
        return str(self.folders[object_id])

    def folder(self, object_id: str) -> Path | None:
        """The object's recordings folder, if there is one."""
        object_id = self.check(object_id)
        return self.folders.get(object_id) or self._by_object.get(self.object_of(object_id))

    def cloud(self, object_id: str) -> np.ndarray | None:
        """The object's point cloud (n_points, 3) from its recordings folder, or None."""
        folder = self.folder(object_id)
        if folder is None:
            return None
        from ..data.recordings import read_recording

        return np.asarray(read_recording(folder).cloud, dtype=float)
