"""Cross-validated w_na on an axis independent of the nouns and one that follows them (issue 18).

Run ``python benchmarks/independent_axis_cv.py [--protocols loo,5] [--repeats 5]`` (about 4 min
for leave-one-out on one core, 30 s for 5 folds).

The data are those of ``tests/concepts/test_independent_axis.py`` (eight nouns of six objects:
heavy-light drawn per object independently of its noun and well perceived, hard-soft following
the noun and barely perceived). In every outer fold :class:`CoLearnerCV` (5 inner folds,
``--repeats`` groupings) chooses the weights on the learning part, for the recommended setting
(Table II's three-means labelling) and the evidence setting (beta-binomial), under the rules
"best" and "one-se". Printed: objects right of 48 per axis, the w_na chosen over the outer
folds, and the mean agreement of the inner repeats. ``docs/beyond_the_paper.md`` quotes a run.
"""

from __future__ import annotations

import argparse
import importlib.util
import sys
import time
from pathlib import Path

import numpy as np
from threadpoolctl import threadpool_limits

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _machine import header
from coconcepts.concepts.settings import setting_params
from coconcepts.evaluation.splits import grouped_splits
from coconcepts.evaluation.weight_choice import RULES
from coconcepts.evaluation.weight_search import CoLearnerCV

TEST_DATA = Path(__file__).resolve().parents[1] / "tests" / "concepts" / "test_independent_axis.py"


def independent_and_dependent():
    """The test's data set, read from the test module itself (one definition of it)."""
    spec = importlib.util.spec_from_file_location("test_independent_axis", TEST_DATA)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module._independent_and_dependent()


def run(protocol: str, repeats: int) -> None:
    X, nouns, poles = independent_and_dependent()
    groups = np.arange(len(X))
    if protocol == "loo":
        splits = [(np.delete(groups, i), np.array([i])) for i in range(len(X))]
    else:
        splits = grouped_splits(nouns, groups, int(protocol), random_state=0)
    for setting in ("recommended", "evidence"):
        for rule in RULES:
            start = time.perf_counter()
            right = dict.fromkeys(poles, 0)
            chosen, agreement = [], []
            for f, (learn, test) in enumerate(splits):
                params = setting_params(setting, weights=False)
                search = CoLearnerCV(n_repeats=repeats, rule=rule, colearner_params=params, random_state=f)
                search.fit(X.iloc[learn], nouns[learn], poles.iloc[learn], groups=groups[learn])
                predicted = search.predict(X.iloc[test])
                for axis in poles:
                    right[axis] += int((predicted[axis].to_numpy() == poles[axis].to_numpy()[test]).sum())
                chosen.append(search.w_na_)
                agreement.append(search.agreement_)
            values, counts = np.unique(chosen, return_counts=True)
            how_often = dict(zip(values.tolist(), counts.tolist(), strict=True))
            print(
                f"{protocol:>4} {setting:12} {rule:7} heavy-light {right['heavy-light']}/48 "
                f"hard-soft {right['hard-soft']}/48  w_na chosen {how_often}  "
                f"agreement {np.mean(agreement):.2f}  ({time.perf_counter() - start:.0f} s)",
                flush=True,
            )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--protocols", default="loo,5", help="'loo' and/or numbers of grouped folds")
    parser.add_argument("--repeats", type=int, default=5, help="inner groupings of CoLearnerCV")
    args = parser.parse_args()
    header("Cross-validated w_na on an independent and a dependent axis")
    with threadpool_limits(1):  # small fits: one thread is faster, and the numbers do not change
        for protocol in args.protocols.split(","):
            run(protocol.strip(), args.repeats)


if __name__ == "__main__":
    main()
