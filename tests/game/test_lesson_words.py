"""One rule for the words of a lesson, in the library, the classroom and fit alike (issue 23)."""

from __future__ import annotations

import pandas as pd
import pytest

from coconcepts.concepts.colearner import CoLearner
from coconcepts.data.table_io import read_table
from coconcepts.data.vocabulary import Axis, check_word
from coconcepts.errors import CoconceptsError, DataError, VocabularyError
from coconcepts.game.classroom import Classroom
from coconcepts.game.lessons import Lesson

CONTROL = ["a\rb", "a\x00b", "a\tb", "a\x0bb", "a\u2028b", "a\x85b", "a,b\nc", "a;b", "", " ball"]


@pytest.fixture()
def table(paper_table):
    return paper_table  # the session's Table I toy table (tests/conftest.py), not built again


@pytest.fixture()
def model(table):
    return CoLearner.from_setting("recommended", random_state=0).fit(
        table.features, table.nouns, table.poles, modalities=table.modalities
    )


@pytest.mark.parametrize("bad", CONTROL)
def test_no_control_character_passes_the_word_rule(bad):
    with pytest.raises(VocabularyError, match="one printable word"):
        check_word(bad, "noun")


def test_printable_words_pass_spaces_inside_included():
    assert check_word("tennis ball", "noun") == "tennis ball"
    assert check_word("grün", "pole") == "grün"


@pytest.mark.parametrize("bad", CONTROL[:7])
def test_the_library_refuses_what_fit_refuses(model, table, bad):
    row = table.features.iloc[[0]]
    with pytest.raises(DataError, match="one printable word"):
        model.partial_fit(row, [bad], None)
    with pytest.raises(VocabularyError, match="one printable word"):
        Lesson("x", row.iloc[0], bad)
    with pytest.raises(CoconceptsError, match="one printable word"):
        Classroom(model).lesson("x", row.iloc[0], bad)
    with pytest.raises(VocabularyError, match="one printable word"):
        Axis("hard", bad)


def test_a_noun_differing_in_case_only_is_refused_as_fit_refuses_it(model, table, tmp_path):
    row = table.features.iloc[[0]]
    with pytest.raises(DataError, match="in case only"):
        model.partial_fit(row, ["BALL"], None)
    with pytest.raises(VocabularyError, match="in case only"):
        Classroom(model).lesson("x", row.iloc[0], "BALL")
    # fit itself, on a table holding both spellings, says the same.
    frame = table.to_frame()
    frame.loc[frame.index[0], "noun"] = "BALL"
    path = tmp_path / "both.csv"
    frame.to_csv(path, index=False)
    with pytest.raises(DataError, match="in case only"):
        read_table(path)


def test_a_table_noun_with_a_tab_is_refused_with_its_row(table, tmp_path):
    frame = table.to_frame()
    frame.loc[frame.index[3], "noun"] = "cu\tp"
    path = tmp_path / "cr.csv"
    frame.to_csv(path, index=False)
    with pytest.raises(DataError, match="one printable word") as caught:
        read_table(path)
    assert caught.value.row is not None and "noun" in str(caught.value)


def test_a_lesson_taught_is_one_fit_accepts(model, table, tmp_path):
    from coconcepts.game.lessons import lessons_frame

    classroom = Classroom(model, lessons=tmp_path / "lessons.sqlite")
    classroom.teach(classroom.lesson("x", table.features.iloc[0], "tennis ball", {"hard-soft": "soft"}))
    lessons = lessons_frame(classroom.lessons, model.feature_names_in_, model.modalities_)
    both = pd.concat([table.to_frame(), lessons], ignore_index=True).fillna("")
    both.to_csv(tmp_path / "together.csv", index=False)
    together = read_table(tmp_path / "together.csv")
    assert "tennis ball" in set(together.nouns)
    CoLearner.from_setting("recommended", random_state=0).fit(together.features, together.nouns, together.poles,
                                                              modalities=together.modalities)
