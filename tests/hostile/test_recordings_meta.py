"""A meta.json nested 100,000 deep among the objects of a lesson surface (issue 23)."""


def test_a_meta_json_nested_too_deep_is_one_line_for_ask(tmp_path, h, tree, model_json, recordings):
    deep = "[" * 100_000 + "]" * 100_000
    (recordings / "ball_01" / "meta.json").write_text('{"object": "ball_01", "x": ' + deep + "}")
    snapshot = tree()
    line = h.error_line(h.invoke("ask", model_json, "--recordings", recordings, "--no-save", input="quit\n"))
    assert line.endswith("ball_01/meta.json: nested deeper than 32 levels")
    snapshot.assert_unchanged()
