"""Pictures of a fitted model's relevance labels: which features each category relies on.

Panel (a) is the relevance of every (category, feature), nouns then adjectives, features grouped
by modality: '+' (consistently positive), '-' (consistently negative) and '*' (inconsistent,
not used by Eq. 3) in three colours. Panel (b) beside it counts, per row, the relevant
features each modality gives. Figures are plain :class:`matplotlib.figure.Figure` objects drawn
with the Agg canvas, so nothing touches pyplot's global state or needs a display.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Patch

from ..concepts.colearner_answers import check_fitted
from ..data.atomic import atomic_write
from ..errors import ParameterError

__all__ = [
    "LABEL_COLOURS",
    "PICTURE_FORMATS",
    "RelevanceRows",
    "picture_format",
    "plot_relevance",
    "relevance_figure",
    "relevance_rows",
]

#: The picture formats :func:`plot_relevance` writes, by the file's suffix.
PICTURE_FORMATS = ("png", "svg", "pdf", "jpg", "jpeg", "webp", "tif", "tiff", "eps")

#: Okabe-Ito colours, distinguishable with the common colour-vision deficiencies.
LABEL_COLOURS = {"+": "#D55E00", "-": "#0072B2", "*": "#E4E4E4"}
LABEL_NAMES = {"+": "'+' consistently positive", "-": "'-' consistently negative", "*": "'*' inconsistent"}
#: Modality colours kept clear of the label colours (no orange, no mid blue).
MODALITY_COLOURS = tuple("#009E73 #CC79A7 #DDCC77 #332288 #882255 #000000 #999999 #44AA99 #AA4499 #117733".split())
#: Above this many features, neighbouring features of a modality share one column.
MAX_COLUMNS = 600


@dataclass(frozen=True)
class RelevanceRows:
    """The relevance labels of a model, one row per noun and per adjective (pole).

    Attributes
    ----------
    names : tuple of str
        Nouns in vocabulary order, then every axis's two poles.
    n_nouns : int
        How many of the rows are nouns.
    labels : ndarray of shape (n_rows, n_features)
        '+', '-' or '*', features reordered so that each modality is contiguous.
    modalities : tuple of str
        The modalities, in order of first appearance.
    spans : tuple of (int, int)
        ``[start, stop)`` of each modality's features in ``labels``.
    fallback : tuple of bool
        Rows with no relevant feature, whose Eq. 3 uses every feature instead.
    """

    names: tuple[str, ...]
    n_nouns: int
    labels: np.ndarray
    modalities: tuple[str, ...]
    spans: tuple[tuple[int, int], ...]
    fallback: tuple[bool, ...]

    def counts(self) -> np.ndarray:
        """Relevant ('+' or '-') features per row and modality, shape (n_rows, n_modalities)."""
        relevant = self.labels != "*"
        return np.column_stack([relevant[:, a:b].sum(axis=1) for a, b in self.spans])


def relevance_rows(model) -> RelevanceRows:
    """The rows of the pictures from a fitted :class:`~coconcepts.concepts.colearner.CoLearner`."""
    check_fitted(model)  # without importing scikit-learn: serve's first page draws these
    nouns = model.noun_classifier_
    rows = [nouns.relevance_[int(np.searchsorted(nouns.classes_, noun))] for noun in model.vocabulary_.nouns]
    names = list(model.vocabulary_.nouns)
    for axis in model.vocabulary_.axes:
        clf = model.axis_classifiers_[axis.name]
        for pole in axis.poles:
            rows.append(clf.relevance_[int(np.searchsorted(clf.classes_, pole))])
            names.append(pole)
    labels = np.asarray(rows, dtype="<U1").reshape(len(names), len(model.modalities_))
    modality_of = np.asarray(model.modalities_, dtype=object)
    order = list(dict.fromkeys(model.modalities_))
    columns = np.concatenate([np.flatnonzero(modality_of == m) for m in order]) if order else np.arange(0)
    sizes = [int(np.sum(modality_of == m)) for m in order]
    stops = np.cumsum(sizes)
    spans = tuple((int(stop - size), int(stop)) for stop, size in zip(stops, sizes, strict=True))
    fallback = tuple(bool(v) for v in ~(labels != "*").any(axis=1))
    return RelevanceRows(tuple(names), len(model.vocabulary_.nouns), labels[:, columns], tuple(order), spans, fallback)


def _binned_colours(rows: RelevanceRows, width: int, min_columns: int = 1) -> tuple[np.ndarray, list[tuple[int, int]]]:
    """An RGB image (n_rows, n_columns, 3): each column the mean colour of its features' labels.

    Columns never straddle two modalities; with one feature per column the three colours are
    exact, with several the colour mixes them in proportion (orange: mostly '+', and so on). A
    modality that would get fewer than ``min_columns`` columns gets one per feature, widened to
    ``min_columns``, so that a small modality beside a large one stays visible and labelled.
    """
    from matplotlib.colors import to_rgb

    palette = {label: np.array(to_rgb(colour)) for label, colour in LABEL_COLOURS.items()}
    rgb = np.zeros((*rows.labels.shape, 3))
    for label, colour in palette.items():
        rgb[rows.labels == label] = colour
    columns, spans = [], []
    sign = np.where(rows.labels == "+", 1, np.where(rows.labels == "-", -1, 0))
    for start, stop in rows.spans:
        first = len(columns)
        block = rgb[:, start:stop]
        if width > 1:
            block = block[:, _seriation(sign[:, start:stop])]
        if -(-(stop - start) // width) < min_columns:
            repeat = -(-min_columns // (stop - start))
            columns.extend(block[:, k] for k in np.repeat(np.arange(stop - start), repeat))
        else:
            columns.extend(block[:, a : a + width].mean(axis=1) for a in range(0, stop - start, width))
        spans.append((first, len(columns)))
    image = np.stack(columns, axis=1) if columns else np.zeros((len(rows.names), 0, 3))
    return image, spans


def _seriation(sign: np.ndarray) -> np.ndarray:
    """An order of the columns of ``sign`` (n_rows, n) that puts alike columns side by side.

    Features sharing a column of the picture should look alike, or their colours mix to mud:
    sort them along the first principal axis of their label vectors (+1, 0, -1 per row), ties
    by how many rows call them '+' rather than '-'.
    """
    centred = sign - sign.mean(axis=1, keepdims=True)
    if sign.shape[1] < 2 or not centred.any():
        return np.argsort(-sign.sum(axis=0), kind="stable")
    _, _, vt = np.linalg.svd(centred, full_matrices=False)
    axis = vt[0] * (1.0 if np.dot(vt[0], sign.sum(axis=0)) >= 0 else -1.0)
    return np.lexsort((-sign.sum(axis=0), -axis))


def relevance_figure(model, *, max_columns: int = MAX_COLUMNS) -> Figure:
    """Two panels: (a) the relevance labels, (b) relevant features per modality.

    Parameters
    ----------
    model : CoLearner
        Fitted.
    max_columns : int, default=600
        Most columns panel (a) draws; with more features, neighbouring features of one
        modality share a column whose colour mixes their labels.

    Returns
    -------
    matplotlib.figure.Figure
    """
    rows = relevance_rows(model)
    n_rows, n_features = rows.labels.shape
    width = max(1, math.ceil(n_features / max_columns))
    # A small modality keeps a visible share (2.5 %) of a binned picture, enough for its label.
    image, spans = _binned_colours(rows, width, 1 if width == 1 else math.ceil(0.025 * max_columns))
    n_columns = image.shape[1]
    show_names = width == 1 and n_columns <= 120
    heat_width = min(15.0, max(6.0, 0.1 * n_columns))
    height = 1.9 + 0.24 * n_rows + (1.1 if show_names else 0.0)
    fig = Figure(figsize=(heat_width + 5.2, height), dpi=130, layout="constrained")
    grid = fig.add_gridspec(1, 2, width_ratios=[heat_width, 4.2])
    heat = fig.add_subplot(grid[0, 0])
    bars = fig.add_subplot(grid[0, 1], sharey=heat)
    _draw_labels(heat, rows, image, spans, width, show_names, model)
    _draw_counts(bars, rows)
    return fig


def _draw_labels(ax, rows: RelevanceRows, image, spans, width: int, show_names: bool, model) -> None:
    n_rows = len(rows.names)
    ax.imshow(image, aspect="auto", interpolation="nearest", extent=(0, image.shape[1], n_rows, 0))
    ax.set_yticks(np.arange(n_rows) + 0.5, rows.names, fontsize=8)
    for start, _stop in spans[1:]:
        ax.axvline(start, color="black", linewidth=1.2)
    ax.axhline(rows.n_nouns, color="black", linewidth=2.0)
    for k in range(rows.n_nouns + 2, n_rows, 2):
        ax.axhline(k, color="white", linewidth=1.0)
    top = ax.secondary_xaxis("top")
    top.set_xticks([(a + b) / 2 for a, b in spans])
    sizes = [b - a for a, b in rows.spans]
    top.set_xticklabels([f"{m}\n({n})" for m, n in zip(rows.modalities, sizes, strict=True)], fontsize=8)
    top.tick_params(length=0)
    narrow = [b - a < 0.05 * image.shape[1] for a, b in spans]
    for label, is_narrow in zip(top.get_xticklabels(), narrow, strict=True):
        if is_narrow:
            label.set_rotation(90)
    if show_names:
        order = np.concatenate([np.flatnonzero(np.asarray(model.modalities_) == m) for m in rows.modalities])
        names = np.asarray(model.feature_names_in_, dtype=object)[order]
        ax.set_xticks(np.arange(len(names)) + 0.5, [str(n) for n in names], rotation=90, fontsize=4.5)
        ax.tick_params(axis="x", length=0)
    else:
        ax.set_xticks([])
    what = (
        "one column per feature"
        if width == 1
        else f"a column per {width} alike features (per feature in a small modality), colour = mix of their labels"
    )
    ax.set_xlabel(f"features grouped by modality ({what})", fontsize=8)
    ax.set_title("(a) relevance of each feature to each noun and adjective", fontsize=10, loc="left")
    handles = [Patch(facecolor=LABEL_COLOURS[k], edgecolor="grey", label=LABEL_NAMES[k]) for k in "+-*"]
    ax.figure.legend(handles=handles, loc="outside lower left", ncols=3, fontsize=8, frameon=False)
    gap = 12 + 5.0 * max(len(name) for name in rows.names)
    groups = (("nouns", 0, rows.n_nouns), ("adjectives", rows.n_nouns, n_rows))
    for text, middle in ((text, (a + b) / 2) for text, a, b in groups if b > a):
        ax.annotate(
            text,
            (0, middle),
            xycoords=ax.get_yaxis_transform(),
            xytext=(-gap, 0),
            textcoords="offset points",
            rotation=90,
            va="center",
            ha="right",
            fontsize=9,
            fontweight="bold",
        )


def _draw_counts(ax, rows: RelevanceRows) -> None:
    counts = rows.counts()
    n_rows = len(rows.names)
    centres = np.arange(n_rows) + 0.5
    left = np.zeros(n_rows)
    for k, modality in enumerate(rows.modalities):
        colour = MODALITY_COLOURS[k % len(MODALITY_COLOURS)]
        ax.barh(
            centres,
            counts[:, k],
            left=left,
            height=0.75,
            color=colour,
            label=modality,
            edgecolor="white",
            linewidth=0.4,
        )
        left += counts[:, k]
    total = counts.sum(axis=1)
    for centre, value, fallback in zip(centres, total, rows.fallback, strict=True):
        text = "0: uses every feature" if fallback else f"{int(value)}"
        ax.text(value, centre, f" {text}", va="center", ha="left", fontsize=7)
    ax.axhline(rows.n_nouns, color="black", linewidth=2.0)
    ax.set_xlim(0, max(1.0, float(total.max())) * 1.25)
    ax.set_ylim(n_rows, 0)
    ax.tick_params(axis="y", labelleft=False, length=0)
    ax.tick_params(axis="x", labelsize=8)
    ax.set_xlabel("relevant features ('+' or '-')", fontsize=8)
    ax.set_title("(b) relevant features per modality", fontsize=10, loc="left")
    handles, labels = ax.get_legend_handles_labels()
    ax.figure.legend(
        handles,
        labels,
        loc="outside lower right",
        ncols=min(7, len(labels)),
        fontsize=8,
        frameon=False,
        title="modality",
        title_fontsize=8,
    )
    ax.spines[["top", "right"]].set_visible(False)


def picture_format(path: str | Path) -> str:
    """The format of the picture file ``path``, read off its suffix; PNG without one.

    Raises
    ------
    ParameterError
        A suffix that is not one of :data:`PICTURE_FORMATS`.

    Examples
    --------
    >>> picture_format("relevance.SVG"), picture_format("relevance.jpg"), picture_format("/dev/stdout")
    ('svg', 'jpg', 'png')
    """
    suffix = Path(path).suffix.lower().lstrip(".")
    if not suffix:
        return "png"
    if suffix not in PICTURE_FORMATS:
        raise ParameterError(
            f"{path}: cannot draw a picture as '.{suffix}'; name a file ending in "
            + ", ".join(f".{name}" for name in PICTURE_FORMATS)
        )
    return suffix


def plot_relevance(model, path: str | Path, *, max_columns: int = MAX_COLUMNS) -> Path:
    """Write :func:`relevance_figure` of ``model`` to ``path``, atomically, in the format of its suffix.

    PNG, SVG, PDF, JPEG, ... (:data:`PICTURE_FORMATS`; PNG for a path without a suffix). A
    failure leaves no partly written file (and an existing ``path`` unchanged).

    Parameters
    ----------
    model : CoLearner
        Fitted.
    path : path-like
        The picture to write.
    max_columns : int, default=600
        See :func:`relevance_figure`.

    Returns
    -------
    Path
        ``path``.

    Raises
    ------
    ParameterError
        A suffix of no picture format (:func:`picture_format`), before anything is drawn.

    Examples
    --------
    >>> import pandas as pd, tempfile, pathlib
    >>> from coconcepts import CoLearner
    >>> X = np.array([[0.0, 5.0], [0.2, 5.1], [3.0, 5.0], [3.1, 4.9]])
    >>> model = CoLearner(random_state=0).fit(X, ["box", "box", "ball", "ball"],
    ...                                       pd.DataFrame({"hard-soft": ["hard", "hard", "soft", "soft"]}))
    >>> out = plot_relevance(model, pathlib.Path(tempfile.mkdtemp()) / "relevance.png")
    >>> out.read_bytes()[:4] == b"\\x89PNG"
    True
    """
    chosen = picture_format(path)
    figure = relevance_figure(model, max_columns=max_columns)
    path = Path(path)
    with atomic_write(path, "wb") as handle:
        figure.savefig(handle, format=chosen)
    return path
