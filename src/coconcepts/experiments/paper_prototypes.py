"""The paper's Tables III and IV as its text prints them, counted per modality.

The strings are those of the paper's extracted text (``shared/paper``), legible in part only:
the extraction dropped and shifted characters, so a row's four cells rarely have the 63, 13, 12
and 12 characters of the modalities (ours: visual 63, audio 13, haptic 12, proprioceptive 12)
and some cells are empty. '_' in the text is read as '-'. What survives is enough for the
shares of '+', '-' and '*', which is all the report compares: 56% '+', 6% '-', 38% '*' over
all 769 legible characters.
"""

from __future__ import annotations

__all__ = ["MODALITIES", "PAPER_PROTOTYPE_STRINGS", "paper_label_counts"]

#: The paper's four modalities, in its column order.
MODALITIES = ("visual", "audio", "haptic", "proprioceptive")

#: Category -> the four cells (visual, audio, haptic, proprioceptive) as printed.
PAPER_PROTOTYPE_STRINGS = {
    "nouns": {
        "box": ('+-++++-+++++++++*****', '-**+**-++-*+*', '', '++*+*+'),
        "cylinder": ('+-+++++++++++++++++++++++++', '******-**+-+', '********', '+++++'),
        "cup": ('++-++++++++****+++', '++-++++++++++++++++++++++++++++++++++++', '', '+'),
        "ball": ('+-+-+++++++++++++++++++++++++++++++++++', '*', '******', '++++++++++'),
    },
    "adjectives": {
        "hard": ('+-+*+++++++++++++++++++++++++++++++++++', '*****+**+++*', '**++****++**', '++*+*+'),
        "soft": ('+-+++*+*++*+***************************', '++*-+++', '', '++*****++'),
        "noisy": ('+++*+*++*+++++*+*+*+++', '+++++++++++++++++++++++++++++++++++++++', '******_', '++*+**'),
        "silent": ('+-+-++++*+*+*++**+*++++*****+***', '', '*****', '++*****+-'),
        "tall": ('+-++-+++++**++*++', '**', '********', '*-+++++'),
        "short": ('****_*+********************************', '*****', '*_*****', '********_'),
        "thin": ('+-+-*-*++++++++++++++++++++++++++++++', '******-+*-*-+', '********', '++++++'),
        "thick": ('+++++*+*+*+*+*+*+*+++++++++++++****-***', '**+*****++-*', '*_*****', '++*+*+'),
        "round": ('+-+*+-++*++**+++++*-**+**++', '**+***+**++-+', '**+*****-**', '+-++*+*+'),
        "edgy": ('+-++++++++++++*****', '-**+**-+*+*+*', '', '++*+**'),
    },
}


def paper_label_counts() -> dict:
    """Counts of '+', '-', '*' in the paper's printed strings, per modality and in all.

    Returns
    -------
    dict
        ``{"nouns" | "adjectives" | "all": {modality | "all": {"+": n, "-": n, "*": n}}}``.

    Examples
    --------
    >>> counts = paper_label_counts()["all"]["all"]
    >>> counts["+"], counts["-"], counts["*"]
    (432, 43, 294)
    """
    out: dict = {}
    for table in ("nouns", "adjectives", "all"):
        tables = ("nouns", "adjectives") if table == "all" else (table,)
        by = {}
        for k, modality in enumerate((*MODALITIES, "all")):
            cells = [
                cell.replace("_", "-")
                for name in tables
                for row in PAPER_PROTOTYPE_STRINGS[name].values()
                for cell in (row if modality == "all" else (row[k],))
            ]
            by[modality] = {symbol: sum(cell.count(symbol) for cell in cells) for symbol in "+-*"}
        out[table] = by
    return out
