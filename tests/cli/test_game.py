"""``coconcepts play`` in a real pseudo-terminal, driven by pexpect with scripted answers.

The model is learned from 20 toy objects labelled with exactly Table I's counts, so the robot's
questions and guesses are those the pure API gives (tests/game/test_game.py).
"""

from __future__ import annotations

import os
import re
import shutil
import signal
import sys

import pytest

pexpect = pytest.importorskip("pexpect")

from coconcepts.concepts.colearner import CoLearner  # noqa: E402
from coconcepts.data.paper import table_i_labels  # noqa: E402
from coconcepts.data.synthetic import make_feature_table  # noqa: E402
from coconcepts.data.table_io import write_table  # noqa: E402

pytestmark = pytest.mark.skipif(sys.platform == "win32", reason="pseudo-terminals need a POSIX system")

TIMEOUT = 60  # generous: the first start of the command line imports scikit-learn and pandas
PROMPT_QUESTION = re.compile(r"\d+\. Is it (?:an? )?(\w+)\? \[yes/no/\?\]")


def lessons_of(model_path):
    """The lessons in force of a model's database, as 'coconcepts lessons MODEL export' writes them."""
    from coconcepts.concepts.colearner import load_model
    from coconcepts.game.disagreement import resolve
    from coconcepts.game.lessons import lessons_table
    from coconcepts.game.lessons_db import LessonsDB

    model = load_model(model_path)
    database = model_path.with_name(model_path.stem + ".lessons.sqlite")
    kept = LessonsDB(database, model.feature_names_in_, model.modalities_).lessons(in_force=True)
    return lessons_table(resolve([k.lesson for k in kept]), model.feature_names_in_, model.modalities_,
                         [k.id for k in kept])


@pytest.fixture()
def files(tmp_path, model_files):
    """A fresh copy of the model (teaching changes it) beside the table."""
    model, table = model_files
    shutil.copy(model, tmp_path / "model.json")
    return tmp_path / "model.json", table


@pytest.fixture(scope="module")
def model_files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("game")
    table = make_feature_table(table_i_labels(), seed=0)
    model = CoLearner(random_state=0).fit(table.features, table.nouns, table.poles, modalities=table.modalities)
    model.save(folder / "model.json")
    write_table(table, folder / "features.csv")
    return folder / "model.json", folder / "features.csv"


def spawn(*args: str):
    script = shutil.which("coconcepts")
    if script is None:
        pytest.skip("the coconcepts console script is not installed")
    env = dict(os.environ, TERM="dumb", NO_COLOR="1", COLUMNS="160", LINES="50")
    child = pexpect.spawn(script, list(args), env=env, encoding="utf-8", timeout=TIMEOUT, dimensions=(50, 160))
    return child


def finish(child) -> int:
    child.expect(pexpect.EOF)
    child.close()
    return child.exitstatus


@pytest.mark.slow
def test_guess_mode_ranks_by_probability_says_when_nothing_fits_and_quits(files):
    model, _ = files
    child = spawn("play", str(model), "--mode", "guess")
    child.expect("learn from you")  # no objects given: it says how to teach it
    child.expect("Adjectives:")
    child.sendline("hard short thick edgy")
    child.expect("ranked by probability")
    child.expect(r"I think it is a box \(\d+% likely; c_n 1\.00\)")
    child.expect("Adjectives:")
    child.sendline("round thin soft tall")  # Table VIII's row that fits no noun
    child.expect("fit none of the nouns I learned well")
    child.expect("Adjectives:")
    child.sendline("hadr round")  # a wrong word: the suggestion, then a new prompt
    child.expect("did you mean 'hard'")
    child.expect("Adjectives:")
    child.sendline("hard soft")
    child.expect("two poles of the axis 'hard-soft'")
    child.expect("Adjectives:")
    child.sendline("quit")
    child.expect("Bye.")
    assert finish(child) == 0


@pytest.mark.slow
def test_questions_without_nouns_surprise_and_maybe(files):
    model, _ = files
    # Thinking of a box, but claiming it is tall: no box the robot learned from was.
    answers = {"edgy": "yes", "round": "no", "soft": "no", "hard": "yes", "silent": "maybe", "noisy": "maybe",
               "tall": "yes", "short": "no", "thin": "no", "thick": "yes"}
    child = spawn("play", str(model), "--mode", "questions", "--no-nouns")
    child.expect("Think of one of: box, cylinder, cup, ball")
    child.expect(PROMPT_QUESTION)
    assert child.match.group(1) == "edgy"  # the most informative adjective (see test_game.py)
    child.sendline("yess")  # a wrong word: a suggestion and the same question again
    child.expect("Did you mean 'yes'")
    child.expect(r"1\. Is it edgy\?")
    child.sendline("yes")
    surprised = False
    while True:
        index = child.expect([PROMPT_QUESTION, "That surprises me", r"Play again\? \[yes/no\]"])
        if index == 0:
            child.sendline(answers[child.match.group(1)])
        elif index == 1:
            child.expect("I thought it was a box, and none of the boxes I learned from was tall")
            surprised = True
        else:
            break
    assert surprised
    assert "box" in re.findall(r"(?:It is a|My best guess: a) (\w+)", child.before)
    child.sendline("no")
    child.expect("Thanks for playing.")
    assert finish(child) == 0


@pytest.mark.slow
def test_questions_end_on_a_noun_and_learn_from_the_player(files):

    model, table = files
    child = spawn("play", str(model), "--mode", "questions", "--table", str(table))
    asked = []
    while True:
        index = child.expect([PROMPT_QUESTION, r"It is a (\w+)!"])
        if index == 1:
            break
        word = child.match.group(1)
        asked.append(word)
        child.sendline("yes" if word == "box" else ("maybe" if len(asked) == 1 else "no"))
    assert child.match.group(1) == "box" and "box" in asked
    child.expect("Which object was it")
    child.sendline("box_02")
    child.expect(r"Thank you: box_02 is a box")
    child.expect(r"I still think it is a box")
    child.expect(r"Play again\? \[yes/no\]")
    child.sendline("no")
    assert finish(child) == 0
    lessons = lessons_of(model)
    assert list(lessons.objects) == ["box_02"] and list(lessons.nouns) == ["box"]
    assert lessons.info["meta:game"].tolist() == ["questions"]


@pytest.mark.slow
def test_describe_teaches_a_new_noun_and_a_waiting_axis_and_survives_a_kill(files):
    from coconcepts.concepts.colearner import load_model

    model, table = files
    child = spawn("play", str(model), "--mode", "describe", "--table", str(table))
    child.expect("Objects: box_01")
    child.expect("Object:")
    child.sendline("box_1")
    child.expect("no object 'box_1' here; did you mean")
    child.expect("Object:")
    child.sendline("ball_05")
    child.expect("ball_05: nouns")
    child.expect("ball_05: adjectives")
    child.expect(r"I would call it an? [\w, ]*ball\.")
    child.expect(r"Is it a ball\? \[yes/no\]")
    child.sendline("no")
    child.expect("What is it, then")
    child.sendline("sponge")
    child.expect("I don't know 'sponge' yet")
    child.sendline("yes")
    child.expect("Are its adjectives right")
    child.sendline("squishy")
    child.expect("a new one goes with its opposite")
    child.expect("Are its adjectives right")
    child.sendline("soft light/heavy")
    child.expect(r"I will keep [\w, ]+ as you said them: all right\?")
    child.sendline("no")  # then one by one: a pole is kept only once the player said it
    child.expect("one by one")
    for answer in ("yes", "?", "no", "?"):
        child.expect(r"Is it (\w+)\? \[yes/no/\?\]")
        child.sendline(answer)
    child.expect("a new kind of object to me")
    child.expect("I will learn light-heavy once I have been shown something heavy too")
    child.expect(r"I now think it is a sponge")
    child.expect("model saved to")
    child.expect("Object:")
    child.kill(signal.SIGKILL)  # killed at a prompt: what was taught is on disk
    child.close(force=True)
    lessons = lessons_of(model)
    assert list(lessons.nouns) == ["sponge"]
    assert lessons.poles.loc["ball_05/1", "hard-soft"] == "soft"
    assert lessons.poles.loc["ball_05/1", "light-heavy"] == "light"
    assert lessons.poles.loc["ball_05/1"].notna().sum() == 3  # the two typed, and the one confirmed
    learned = load_model(model)
    assert "sponge" in learned.vocabulary_.nouns and "light-heavy" not in learned.vocabulary_.axis_names


@pytest.mark.slow
def test_ask_asks_the_least_certain_object_and_learns_the_answer(files):
    from coconcepts.data.table_io import read_table
    from coconcepts.game.ask import rank_objects

    model_path, table = files
    from coconcepts.concepts.colearner import load_model

    first = rank_objects(load_model(model_path), read_table(table).features)[0].object
    child = spawn("ask", str(model_path), "--table", str(table), "--no-save")
    child.expect(rf"{first}: I think it is a (\w+)")
    child.expect(rf"What is {first}\?")
    child.sendline("")  # Enter: the robot's noun is right
    child.expect("Are its adjectives right")
    child.sendline("")  # Enter: all of them, once the robot has said which it keeps
    child.expect(r"I will keep [\w, ]+ as you said them: all right\?")
    child.sendline("yes")
    child.expect(rf"Thank you: {first} is a")
    child.expect(r"What is \w+\?")
    child.sendline("?")  # skip this one
    child.expect(r"What is \w+\?")
    child.sendline("quit")
    child.expect("Bye.")
    assert finish(child) == 0
    lessons = lessons_of(model_path)
    assert list(lessons.objects) == [first] and lessons.poles.loc[f"{first}/1"].notna().all()
    assert lessons.info["meta:origin"].tolist() == ["ask"] and lessons.info["meta:teacher"].iloc[0] != ""


def test_guess_command_prints_a_table_ranked_by_probability(files):
    # One shot, no prompt: run in-process (starting the script costs seconds on a busy machine).
    from typer.testing import CliRunner

    from coconcepts.cli import app

    model, _ = files
    result = CliRunner().invoke(app, ["guess", str(model), "hard", "round"], env={"COLUMNS": "160"})
    assert result.exit_code == 0, result.output
    rows = re.findall(r"(\d) +. (\w+) +. +(\d+)% +. +(\d\.\d\d)", result.output)
    assert [(rank, noun, c_n) for rank, noun, _, c_n in rows] == [
        ("1", "cylinder", "1.00"),
        ("2", "cup", "1.00"),
        ("3", "ball", "0.50"),
        ("4", "box", "0.50"),
    ]
    probabilities = [int(p) for _, _, p, _ in rows]
    assert probabilities == sorted(probabilities, reverse=True)
    assert "ranked by probability" in result.output
    result = CliRunner().invoke(app, ["guess", str(model), "hadr"])
    assert result.exit_code == 1
    assert "did you mean 'hard'" in result.output
    result = CliRunner().invoke(app, ["ask", str(model)])
    assert result.exit_code == 1 and "--table" in result.output
