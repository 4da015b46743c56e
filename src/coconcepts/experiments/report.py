"""The simulated run's report: report.md beside the paper's numbers, the figures, results.json."""

from __future__ import annotations

import json
from pathlib import Path

from ..data.atomic import atomic_write
from ..data.paper import table_i_counts, table_ii_prototypes
from .figures import plot_fig_5a, plot_fig_5b
from .report_departures import departure_lines
from .report_paper_confidence import paper_confidence_lines
from .report_sections import (
    fig_5a_lines,
    fig_5b_lines,
    pct,
    table,
    table_v_lines,
    test_accuracy_lines,
)
from .report_tables import disagreement_lines, table_viii_lines, tables_iii_iv_lines, tables_vi_vii_lines
from .seeds_spread import spread_lines

__all__ = ["cooccurrence_lines", "write_report", "write_results"]

#: The report's files, in the order :func:`write_report` returns them.
REPORT_FILES = ("report.md", "fig5a.png", "fig5b.png", "results.json")


def _agreeing(ours: dict, theirs: dict) -> int:
    return sum(ours[noun][a] == theirs[noun][a] for noun in theirs for a in theirs[noun] if noun in ours)


def cooccurrence_lines(results: dict, *, compare_with_paper: bool) -> list[str]:
    """Tables I and II: the learned co-occurrence prototypes (and, on the paper's words, the paper's)."""
    prototypes = results["cooccurrence_prototypes"]
    adjectives = list(next(iter(prototypes.values())))
    lines = ["## Tables I and II: our learned co-occurrence, checked against the paper's", ""]
    if compare_with_paper:
        counts_match = results["cooccurrence_counts"] == table_i_counts().to_dict("index")
        paper_ii = table_ii_prototypes().to_dict("index")
        n_pairs = sum(len(row) for row in paper_ii.values())
        lines += [
            f"Learning-set counts equal the paper's Table I: **{'yes' if counts_match else 'no'}**. "
            f"Co-occurrence prototypes equal Table II: **{'yes' if prototypes == paper_ii else 'no'}** "
            f"({_agreeing(prototypes, paper_ii)} of {n_pairs} pairs).",
            "",
        ]
    lines += table(["noun", *adjectives], [[n, *[prototypes[n][a] for a in adjectives]] for n in prototypes])
    return lines


def _plainly(results: dict) -> list[str]:
    """What a reader must know to read the numbers, said here rather than only in docs/."""
    s, makeup = results["settings"], results["test_makeup"]
    paper_ii = table_ii_prototypes().to_dict("index")
    by_rgng = results["cooccurrence_prototypes_rgng"]
    rgng = _agreeing(by_rgng, paper_ii)
    n_pairs = sum(len(row) for row in paper_ii.values())
    differing = ", ".join(
        f"{noun}–{a} '{by_rgng[noun][a]}' for '{label}'"
        for noun, row in paper_ii.items()
        for a, label in row.items()
        if noun in by_rgng and by_rgng[noun][a] != label
    )
    cv = results["table_v"].get("cv")
    svm_cv = f"; cross-validated on the learning set it gets {pct(cv['svm']['adjectives']['overall'])}" if cv else ""
    return [
        "## Read this first",
        "",
        f"- **Table II comes from three-means, not RGNG.** Algorithm 1 clusters with RGNG; on the 40 co-occurrence "
        f"fractions of the learning set, RGNG (seeded from this run) labels {rgng} of {n_pairs} pairs as the "
        f"paper's Table II does ({differing or 'none differs'}: its repulsion pushes the outer nodes beyond 0 and "
        "1), while three-means started at the minimum, median and maximum gives Table II. The co-occurrence "
        "uses three-means; the noun and adjective prototypes (Tables III, IV) use RGNG.",
        _test_set_line(results["settings"], makeup),
        "- **s_comb is normalised.** Eq. 4's s_comb is divided by its sum over the nouns and Eq. 7's over an "
        "axis's two poles, so that they read as confidences (the paper's Table VII sums to 100% per object). "
        "This changes no prediction.",
        f"- **The SVM's learning-set figure is on its own data.** Table V's 'own data' SVM predicts the objects it "
        f"was fitted on ({pct(results['table_v']['svm']['adjectives']['overall'])} of the poles){svm_cv}.",
        "- **Ties.** In Figs. 5a and 5b ties of s_comb are broken by s_perc; in Table VIII ties are shown as ties "
        "and never counted as agreement.",
        _seed_rule(s),
    ]


def _test_set_line(s: dict, makeup: dict) -> str:
    """What the test objects are: of their nouns' learning objects' kinds, or ``TEST_MAKEUP``'s list."""
    if s.get("test_objects") == "as_learning":
        return (
            "- **The test objects are of the learning objects' kinds.** The paper's 40 "
            "objects were \"arbitrarily divided into two equal groups\"; here each noun's five test objects take "
            "the labels of its learning objects, spread evenly over them (`--test-objects as_learning`, the "
            "`icub` world's; `coconcepts.world.catalogue`), with bodies drawn afresh and labelled by simulated "
            f"people, so {makeup['n_unseen']} of the {makeup['n_pairs']} test (object, axis) pairs carry a pole "
            "that no learning object of their noun had. `--test-objects varied` tests kinds the learning set "
            "lacks (a tall cup, a soft box), on which the noun's co-occurrence can only pull the wrong way."
        )
    examples = ", ".join(makeup["examples"][:5])
    return (
        "- **The test set is a hand-written list, not a draw.** The 20 test objects have the make-up of "
        "`coconcepts.world.catalogue.TEST_MAKEUP`, chosen so that every pole occurs, and it includes kinds the "
        f"learning set lacks: {makeup['n_unseen']} of the {makeup['n_pairs']} test (object, axis) pairs carry a "
        f"pole that no learning object of their noun had ({examples}). On those, the noun's co-occurrence can "
        "only pull the wrong way."
    )


def _seed_rule(s: dict) -> str:
    """The one seed rule, and what each command of the README's walk-through prints because of it."""
    seed = s["seed"]
    if s.get("model_seed") != seed:  # a library call with the co-learner's own stream
        model = f"the co-learner with a stream of its own ({s.get('model_seed')})"
        walk = ""
    else:
        from ..world import DEFAULT_SENSORS, sensor_parameters

        model = f"the co-learner with {seed} itself"
        sensors = s.get("sensors", DEFAULT_SENSORS)
        own = sensor_parameters(sensors).test_makeup
        world = "" if sensors == DEFAULT_SENSORS else f" --sensors {sensors}"
        if s.get("test_objects", own) != own:
            world += f" --test-objects {s['test_objects']}"
        walk = (
            f" So `coconcepts simulate --seed {seed}{world}`, `extract`, `split`, `fit --setting paper --seed {seed}` "
            "and `predict` make this run's features and model and print the test set's s_comb row "
            "(`predict --perceptual`: its s_perc row; `fit`'s default setting, axis-weights, is another "
            f"method than the paper's); `coconcepts evaluate LEARN --test TEST --seed {seed}` gives each of its "
            "co-learner rows a stream of its own, so that no row depends on another, and its co-learner rows "
            "are then another draw of RGNG's clusters (it says so under its table); its SVM row is this report's."
        )
    return (
        f"- **One seed rule.** Seed {seed} makes the world and seeds {model}, the SVM with the seed "
        "`coconcepts evaluate` gives its SVM row, and the corruptions of Fig. 5b with a stream of their own "
        f"(`coconcepts.seeds`).{walk}"
    )


def _at_paper_confidence(results: dict) -> str:
    """A sentence on Fig. 5a at the paper's confidence (the hybrid readings), where the run measured it."""
    readings = results.get("paper_confidence")
    if not readings:
        return ""
    weights = results["settings"]["weights"]
    k = weights.index(0.2) if 0.2 in weights else 0
    n = len(next(iter(readings.values()))["seeds"])
    said = "; ".join(
        f"`{name}` (median s_perc {pct(r['median_s_perc']['mean'])}, {pct(r['below_62_5']['mean'])} of the pairs "
        f"below 62.5%) from {pct(r['fig_5a']['mean'][0])} to {pct(r['fig_5a']['mean'][k])} at w_na = 0.2, higher "
        f"in {r['fig_5a']['seeds_0_2_beats_0']} of {n} worlds"
        for name, r in readings.items()
    )
    return (
        f" At the paper's confidence (the hybrid readings) the adjectives rise: {said}; see \"Figs. 5a and 5b at "
        "the paper's confidence\"."
    )


def _differences(results: dict) -> list[str]:
    ta, tv = results["test_accuracy"], results["table_v"]
    fig_a = [p["overall"] for p in results["fig_5a"]]
    fig_b, clean_b = results["fig_5b"]["mean"], results["fig_5b"]["clean"]
    gain = max(fig_a) - fig_a[0]
    if max(fig_a) <= fig_a[0]:
        adjectives = "no weight of the noun's co-occurrence does better"
    elif gain < 0.03:
        adjectives = (
            f"with the noun's co-occurrence the best is {pct(max(fig_a))}, one or two (object, axis) pairs of "
            "100, which we do not read as an effect"
        )
    else:
        adjectives = (
            f"with the noun's co-occurrence the best is {pct(max(fig_a))}, {gain:.0%} more, as the paper reports"
        )
    return [
        "- **The objects are not the paper's.** The iCub recordings are not public; ours come from a simulated "
        f"tabletop world (`docs/world.md`, sensors `{results['settings'].get('sensors', 'ideal')}`) whose noise "
        "levels come from physics and published figures (where none was found, `docs/world.md` says what was "
        "chosen and why), none tuned on Fig. 5a. Only Tables I and II can match by construction; every other "
        "number is a measurement of the method on a different world. Perception here is surer of itself than "
        "the paper's (departure (i) below), because Table I's rare poles read on standardised features "
        "leave the common poles few relevant features (departure (a)); that, not the sensors' noise nor "
        "the objects' forms, is what keeps Fig. 5a from rising by more than a point or two."
        + _at_paper_confidence(results),
        f"- **Nouns.** s_perc names {pct(tv['s_perc']['nouns'])} of the learning and {pct(ta['s_perc']['nouns'])} "
        "of the test objects (the paper: 100% on both). "
        + (
            "As in the paper, perception alone leaves nouns little room to improve."
            if ta["s_perc"]["nouns"] >= 0.95
            else "Our test objects are new draws of size, material, contents and placement, and 20 learning "
            "objects are few for 100 features, so perception alone does not name every test object."
        ),
        f"- **Adjectives.** Perception alone gives {pct(fig_a[0])} on the test set; {adjectives}. Co-occurrence "
        "can only help where Table II is informative for the test object's noun (it marks cylinders '*' on "
        "tall-short and thin-thick, balls '*' on hard-soft), and where a test object is unlike its noun's "
        "learning objects it pulls the wrong way"
        + (
            " (a soft box, a tall cup: this run's test objects are `varied`, kinds rare or absent in learning "
            "among them)"
            if results["settings"].get("test_objects") == "varied"
            else " (the test objects are of their noun's learning objects' kinds, as the paper's 40 objects "
            "\"arbitrarily divided\" in two would be, but their bodies are drawn afresh and people label the "
            "borderline ones either way)"
        )
        + "; `docs/world.md` counts how often perception and co-occurrence disagree.",
        f"- **Nouns with corrupted perception (Fig. 5b).** Corrupting 40% of the objects puts noun accuracy at "
        f"{pct(fig_b[0])} (about 0.6 of the clean {pct(clean_b[0])}); the best weight gives {pct(max(fig_b))}. "
        "Table II gives box, cup and ball the same '+' on short and thick, so the adjectives' c_n separates "
        "nouns poorly.",
        f"- **SVM.** The SVM gets {pct(ta['svm']['nouns'])} of nouns and {pct(ta['svm']['adjectives']['overall'])} "
        f"of poles on the test set, against s_perc's {pct(ta['s_perc']['nouns'])} and "
        f"{pct(ta['s_perc']['adjectives']['overall'])}. "
        + (
            "Unlike the paper, the SVM is the better of the two here."
            if ta["svm"]["adjectives"]["overall"] > ta["s_perc"]["adjectives"]["overall"]
            else "As in the paper, the prototypes do at least as well."
        ),
    ]


def _sections(results: dict) -> list[str]:
    s = results["settings"]
    lines = [
        "# coconcepts: the paper's evaluation, reproduced",
        "",
        f"Simulated world, seed {s['seed']}, sensors `{s.get('sensors', 'ideal')}`: {s['n_learn']} learning and "
        f"{s['n_test']} test objects, {s['n_features']} features from raw recordings; relevance by "
        f"`{s['relevance']}`; co-occurrence weight {s['table_weight']} in Tables VI and VII; Fig. 5b averages "
        f"{s['n_corruption_seeds']} corruptions. Every number here is in `results.json`.",
        "",
        *_plainly(results),
        "",
        *table_v_lines(results),
        "",
        *test_accuracy_lines(results),
        "",
        *fig_5a_lines(results),
        "",
        *fig_5b_lines(results),
        "",
        *spread_lines(results),
        *paper_confidence_lines(results),
        "",
        *disagreement_lines(results),
        "",
        *cooccurrence_lines(results, compare_with_paper=True),
        "",
        *tables_iii_iv_lines(results),
        "",
        *tables_vi_vii_lines(results),
        "",
        *table_viii_lines(results),
        "",
        "## Where and why the numbers differ",
        "",
        *_differences(results),
        "",
        *departure_lines(results),
    ]
    return lines


def write_results(results: dict, out_dir: Path, lines: list[str]) -> list[Path]:
    """Write the figures, ``results.json`` and ``report.md`` (from ``lines``), each atomically."""
    out_dir.mkdir(parents=True, exist_ok=True)
    plot_fig_5a(results, out_dir / "fig5a.png")
    plot_fig_5b(results, out_dir / "fig5b.png")
    with atomic_write(out_dir / "results.json") as handle:
        json.dump(results, handle, indent=1, allow_nan=True)
        handle.write("\n")
    with atomic_write(out_dir / "report.md") as handle:
        handle.write("\n".join(lines) + "\n")
    return [out_dir / name for name in REPORT_FILES]


def write_report(results: dict, out_dir: str | Path) -> list[Path]:
    """Write ``report.md``, ``fig5a.png``, ``fig5b.png`` and ``results.json`` into ``out_dir``.

    Every file is written to a temporary name and renamed, so a failure leaves no partial file.
    """
    return write_results(results, Path(out_dir), _sections(results))
