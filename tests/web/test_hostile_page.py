"""The running page under attack: cross-site posts, control characters, streamed and slow bodies,
idle connections, the network token, bad ports. Each is tried against the real server (uvicorn on
loopback, as ``coconcepts serve`` runs it), not only against the app."""

from __future__ import annotations

import shutil
import signal
import socket
import subprocess
import time

import httpx
import pytest
from typer.testing import CliRunner

from coconcepts.cli import app

from .conftest import free_port, make_app, serve_in_thread


def lessons_kept(classroom) -> int:
    return len(classroom.lessons)


@pytest.fixture()
def quick(files):
    """The page with short timeouts (1 s for a request's head, 1 s for its body), served on loopback."""
    app, classroom = make_app(files, body_timeout=1.0)
    server, thread, port = serve_in_thread(app, head_timeout=1.0)
    yield port, classroom
    server.should_exit = True
    thread.join(timeout=15)


def lesson(noun: str = "box") -> dict[str, str]:
    return {"object": "box_01", "noun": noun, "game": "describe", "teacher": "ann"}


@pytest.mark.parametrize(
    ("headers", "says"),
    [
        ({"Origin": "null"}, "Origin: null"),
        ({"Sec-Fetch-Site": "cross-site"}, "Sec-Fetch-Site"),
        ({"Referer": "http://evil.example/form.html"}, "Referer"),
        ({"Origin": "http://127.0.0.1.evil.example"}, "Origin"),
    ],
)
def test_a_cross_site_post_teaches_nothing(live, headers, says):
    url, classroom, _ = live
    response = httpx.post(url + "/teach", data=lesson(), headers=headers, timeout=30)
    assert response.status_code == 403 and says in response.text
    assert classroom.kept() == []


def test_a_same_site_post_still_teaches(live):
    url, classroom, _ = live
    host = url.split("://", 1)[1]
    for headers in ({"Origin": url}, {"Sec-Fetch-Site": "same-origin", "Referer": url + "/object/box_01"}, {}):
        response = httpx.post(url + "/teach", data=lesson(), headers={"Host": host, **headers}, timeout=60)
        assert response.status_code == 200, response.text
    assert lessons_kept(classroom) == 3


@pytest.mark.parametrize("bad", ["a\rb", "a\x00b", "a\tb", "a\x0bb", "a\u2028b", "a\x85b", "a,b\nc"])
def test_a_word_with_a_control_character_is_refused(live, bad):
    url, classroom, _ = live
    response = httpx.post(url + "/teach", data={**lesson(bad), "new": "yes"}, timeout=30)
    assert response.status_code == 400 and "one printable word" in response.text
    pole = httpx.post(url + "/teach", data={**lesson(), "adjectives": f"{bad}/other"}, timeout=30)
    assert pole.status_code == 400
    assert classroom.kept() == []


def _raw(port: int, data: bytes, *, timeout: float = 10.0) -> socket.socket:
    sock = socket.create_connection(("127.0.0.1", port), timeout=timeout)
    sock.sendall(data)
    return sock


def _status(sock: socket.socket) -> int:
    reply = b""
    while b"\r\n" not in reply:
        chunk = sock.recv(4096)
        if not chunk:
            break
        reply += chunk
    return int(reply.split(b" ", 2)[1]) if reply else 0


def test_a_streamed_body_past_the_limit_is_refused_at_once(quick):
    port, classroom = quick
    head = (b"POST /teach HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/x-www-form-urlencoded\r\n"
            b"Transfer-Encoding: chunked\r\n\r\n")
    sock = _raw(port, head)
    chunk = b"a" * 4096
    for _ in range(5):  # 20 KiB, then nothing more: the answer must come without the rest
        sock.sendall(b"%x\r\n%s\r\n" % (len(chunk), chunk))
    assert _status(sock) == 413
    sock.close()
    assert lessons_kept(classroom) == 0


@pytest.mark.slow
def test_a_declared_body_past_the_limit_and_a_slow_body(quick):
    port, _ = quick
    big = _raw(port, b"POST /teach HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 99999999\r\n\r\n")
    assert _status(big) == 413
    slow = _raw(port, b"POST /teach HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/x-www-form-urlencoded"
                      b"\r\nContent-Length: 100\r\n\r\nobject=box")
    started = time.monotonic()
    assert _status(slow) == 408
    assert time.monotonic() - started < 8
    big.close()
    slow.close()


@pytest.mark.slow
def test_idle_and_half_sent_connections_neither_lock_players_out_nor_stay(quick):
    port, _ = quick
    idle = [_raw(port, b"GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n" if i % 2 else b"") for i in range(80)]
    response = httpx.get(f"http://127.0.0.1:{port}/", timeout=30)
    assert response.status_code == 200
    time.sleep(2.5)  # past the head timeout (1 s here, 10 s as served)
    closed = 0
    for sock in idle:
        sock.settimeout(5)
        try:
            closed += sock.recv(100) == b""
        except OSError:
            closed += 1
        sock.close()
    assert closed == len(idle)


def test_a_page_served_with_a_token_refuses_requests_without_it(files):
    token = "s3cret-token"
    app, classroom = make_app(files, token=token)
    server, thread, port = serve_in_thread(app)
    url = f"http://127.0.0.1:{port}"
    try:
        assert httpx.get(url + "/", timeout=30).status_code == 403
        assert httpx.get(url + "/?token=wrong", timeout=30).status_code == 403
        forged = httpx.post(url + "/teach", data=lesson(), headers={"Host": "127.0.0.1"}, timeout=30)
        assert forged.status_code == 403 and lessons_kept(classroom) == 0
        # An honest phone on the network: another Host name, the token in the address, then its cookie.
        with httpx.Client(base_url=url, headers={"Host": "192.0.2.7:8000"}, timeout=60) as phone:
            first = phone.get(f"/?token={token}")
            assert first.status_code == 200 and "samesite=strict" in first.headers["set-cookie"].lower()
            assert phone.get("/object/box_01").status_code == 200
            taught = phone.post("/teach", data=lesson(), headers={"Origin": "http://192.0.2.7:8000"})
            assert taught.status_code == 200
            foreign = phone.post("/teach", data=lesson(), headers={"Origin": "http://evil.example"})
            assert foreign.status_code == 403
        assert lessons_kept(classroom) == 1
    finally:
        server.should_exit = True
        thread.join(timeout=15)


def _serve(files, *args: str, wait: float = 60.0) -> subprocess.Popen:
    script = shutil.which("coconcepts")
    if script is None:
        pytest.skip("needs the coconcepts console script")
    return subprocess.Popen([script, "serve", str(files["model"]), "--table", str(files["table"]), *args],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


@pytest.mark.slow
def test_a_port_out_of_range_is_one_line(files):
    # Above the range through the console script, as a user meets it; below it, the same check
    # in this process (a process of its own costs seconds of start-up and shows nothing more).
    server = _serve(files, "--port", "70000")
    output, _ = server.communicate(timeout=120)
    assert server.returncode == 1, output
    below = CliRunner().invoke(app, ["serve", str(files["model"]), "--table", str(files["table"]), "--port", "-1"])
    assert below.exit_code == 1, below.output
    for shown in (output, below.output):
        assert "--port must be from 0" in shown and "Traceback" not in shown and "playing at" not in shown
        assert len(shown.strip().splitlines()) == 1


@pytest.mark.slow
def test_a_busy_port_is_one_line_before_anything_else(files):
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen(1)
        server = _serve(files, "--port", str(taken.getsockname()[1]))
        output, _ = server.communicate(timeout=120)
    assert server.returncode == 1, output
    assert output.strip().splitlines() == [output.strip()] and "the port is in use" in output
    assert "playing at" not in output


@pytest.mark.slow
def test_serving_to_the_network_warns_and_prints_the_token(files):
    port = free_port()
    server = _serve(files, "--host", "0.0.0.0", "--port", str(port))
    try:
        lines = []
        deadline = time.monotonic() + 90
        while not any("playing at" in line for line in lines) and time.monotonic() < deadline:
            line = server.stdout.readline()
            if not line:
                break
            lines.append(line)
        shown = "".join(lines)
        assert "warning: serving to the network" in shown, shown
        token = shown.split("?token=", 1)[1].split()[0]
        assert httpx.get(f"http://127.0.0.1:{port}/", timeout=30).status_code == 403
        assert httpx.get(f"http://127.0.0.1:{port}/?token={token}", timeout=60).status_code == 200
    finally:
        server.send_signal(signal.SIGINT)
        server.communicate(timeout=30)
    assert server.returncode == 0
