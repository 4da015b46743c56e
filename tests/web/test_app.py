"""The page through Starlette's test client: every page, every refusal, a lesson, many at once."""

from __future__ import annotations

import warnings
from concurrent.futures import ThreadPoolExecutor
from html import unescape

import httpx
import pandas as pd
import pytest

from coconcepts.concepts.colearner import CoLearner, load_model
from coconcepts.data.table_io import read_table

from .conftest import lessons_in, make_app


@pytest.fixture()
def client(files):
    with warnings.catch_warnings():
        # Starlette 1.x would rather drive its test client with httpx2; httpx still works.
        warnings.filterwarnings("ignore", message="Using `httpx` with `starlette.testclient`")
        from starlette.testclient import TestClient
    app, classroom = make_app(files)
    with TestClient(app, base_url="http://127.0.0.1:8000") as client:
        client.classroom = classroom
        yield client


def test_every_page_answers(client):
    home = client.get("/")
    assert home.status_code == 200 and "box_01" in home.text and 'src="/cloud/box_01"' in home.text
    page = client.get("/object/box_01")
    assert page.status_code == 200 and "I think it is" in page.text and 'name="pole:hard-soft"' in page.text
    svg = client.get("/cloud/box_01")
    assert svg.status_code == 200 and svg.headers["content-type"].startswith("image/svg+xml")
    assert svg.text.count("<circle") == 600
    assert client.get("/prototype/box").status_code == 200
    assert "consistently positive" in client.get("/prototype/hard").text
    guess = client.get("/guess", params={"adjectives": "round thin soft tall"})
    assert guess.status_code == 200 and "fit none of the nouns" in guess.text
    assert client.get("/questions").status_code == 200
    assert "Tell me about" in client.get("/ask").text
    assert client.get("/static/style.css").status_code == 200


@pytest.mark.parametrize(
    ("method", "url", "data", "status", "says"),
    [
        ("get", "/object/box_1", None, 404, "did you mean"),
        ("get", "/cloud/box_02", None, 404, "no recording"),
        ("get", "/prototype/zebra", None, 404, "no noun or adjective"),
        ("get", "/guess?adjectives=hadr", None, 400, "did you mean"),
        ("get", "/questions?a=hard", None, 400, "an answer is"),
        ("get", "/questions?a=zebra:yes", None, 400, "unknown adjective"),
        ("get", "/questions?a=hard:yes&a=soft:no", None, 400, "asked about already"),
        ("get", "/ask?skip=nothing", None, 400, "no object"),
        ("get", "/teach", None, 405, ""),
        ("post", "/teach", {"noun": "box"}, 400, "names no object"),
        ("post", "/teach", {"object": "zebra_1", "noun": "box"}, 404, "no object"),
        ("post", "/teach", {"object": "box_01", "noun": ""}, 400, "say what"),
        ("post", "/teach", {"object": "box_01", "noun": "bxo"}, 400, "Did you mean 'box'"),
        ("post", "/teach", {"object": "box_01", "noun": "box", "pole:hard-soft": "squishy"}, 400, "not a pole"),
        ("post", "/teach", {"object": "box_01", "noun": "box", "pole:big-small": "big"}, 400, "unknown axis"),
        ("post", "/teach", {"object": "box_01", "noun": "box", "adjectives": "hard soft"}, 400, "both poles"),
        ("post", "/teach", {"object": "box_01", "noun": "box", "game": "chess"}, 400, "game must be"),
        ("post", "/teach", {"object": "box_01", "noun": "box", "colour": "red", "teacher": "ann"}, 400,
         "unknown field"),
        ("post", "/teach", {"object": "box_01", "noun": "box"}, 400, "say who you are"),
        ("post", "/teach", {"object": "box_01", "noun": "box", "teacher": "a\rb"}, 400, "one printable word"),
        ("post", "/undo", {"lesson": "x"}, 400, "names one lesson"),
        ("post", "/undo", {"lesson": "7"}, 400, "no lesson 7"),
    ],
)
def test_malformed_requests_get_a_4xx_and_a_message(client, method, url, data, status, says):
    response = getattr(client, method)(url, data=data) if data is not None else getattr(client, method)(url)
    assert response.status_code == status
    assert says in unescape(response.text)
    assert client.classroom.lessons == []  # nothing was learned


def test_refusals_before_the_game_sees_the_request(client):
    assert client.post("/teach", content=b"{}", headers={"content-type": "application/json"}).status_code == 415
    big = {"object": "box_01", "noun": "box", "adjectives": "x" * 20_000}
    assert client.post("/teach", data=big).status_code == 413
    other_site = client.post("/teach", data={"object": "box_01", "noun": "cup"}, headers={"origin": "http://evil.test"})
    assert other_site.status_code == 403
    assert client.get("/", headers={"host": "evil.test"}).status_code == 400  # DNS rebinding
    assert client.classroom.lessons == []


def test_a_lesson_is_saved_and_the_next_answer_changes(client, files):
    before = client.get("/object/box_01").text
    assert "new kind" in before
    for _ in range(4):  # a person insists that this box is a sponge
        taught = client.post("/teach", data={"object": "box_01", "noun": "sponge", "new": "yes", "teacher": "ann",
                                             "pole:hard-soft": "soft", "adjectives": "light/heavy"})
        assert taught.status_code == 200 and "Thank you" in taught.text
    assert "I will learn light-heavy once I have been shown something heavy too" in taught.text
    assert 'I now think it is a <strong>sponge</strong>' in taught.text or "still" in taught.text
    page = client.get("/object/box_01").text
    assert '<strong id="noun">sponge</strong>' in page
    lessons = lessons_in(files)
    assert len(lessons) == 4 and set(lessons.nouns) == {"sponge"}
    assert set(lessons.info["meta:game"]) == {"describe"}
    assert "sponge" in load_model(files["model"]).vocabulary_.nouns


def test_twenty_questions_in_the_address_ends_with_the_teaching_form(client):
    url, answers = "/questions", []
    for _ in range(25):
        page = client.get(url, params=[("a", a) for a in answers])
        assert page.status_code == 200
        if 'id="question"' not in page.text:
            break
        value = page.text.split('name="a" value="')[-3].split('"')[0]  # the "yes" button of the question
        word = value.rsplit(":", 1)[0]
        answers.append(f"{word}:{'yes' if word == 'box' else 'no'}")
    assert 'id="verdict"' in page.text and "<strong>box</strong>" in page.text
    assert 'action="/teach"' in page.text and 'value="questions"' in page.text


@pytest.mark.slow
def test_many_simultaneous_lessons_from_many_players(live):
    url, _, files = live
    objects = read_table(files["table"])
    rows = list(objects.features.index) * 2  # 40 lessons, 16 at a time

    def teach(row):
        with httpx.Client(base_url=url, timeout=60) as http:
            return http.post("/teach", data={"object": row, "noun": objects.nouns[row], "game": "ask",
                                             "teacher": f"player{len(row) % 3}"}).status_code

    with ThreadPoolExecutor(max_workers=16) as pool:
        statuses = list(pool.map(teach, rows, timeout=240))
    assert statuses == [200] * len(rows)
    lessons = lessons_in(files)
    assert len(lessons) == 40 and sorted(lessons.objects) == sorted(rows)
    learn = files["learn"]
    poles = pd.concat([learn.poles, pd.DataFrame(index=lessons.features.index)]).astype(object)
    fresh = CoLearner.from_setting("recommended", random_state=0).fit(
        pd.concat([learn.features, lessons.features]), [*learn.nouns, *lessons.nouns],
        poles.where(poles.notna(), None), modalities=learn.modalities,
    )
    saved = load_model(files["model"])
    pd.testing.assert_frame_equal(saved.predict_nouns(objects.features), fresh.predict_nouns(objects.features),
                                  atol=1e-12)


def test_a_model_that_cannot_be_saved_says_so_naming_the_path_and_keeps_nothing(files, tmp_path):
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="Using `httpx` with `starlette.testclient`")
        from starlette.testclient import TestClient
    from coconcepts.game import Classroom, Shelf

    model = load_model(files["model"])
    blocked = tmp_path / "now-a-file" / "model.json"
    blocked.parent.write_text("the model's folder became a file")
    classroom = Classroom(model, lessons=files["lessons"], save=blocked)
    from coconcepts.web import create_app

    app = create_app(classroom, Shelf(model, table=read_table(files["table"])))
    with TestClient(app, base_url="http://127.0.0.1:8000") as client:
        response = client.post("/teach", data={"object": "box_01", "noun": "cup", "teacher": "ann"})
    assert response.status_code == 500
    assert "cannot save the model" in unescape(response.text) and str(blocked) in unescape(response.text)
    assert classroom.kept() == []
