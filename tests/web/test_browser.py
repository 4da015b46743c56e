"""The page in a real headless browser (Debian's chromium and chromedriver, driven by Selenium):
play twenty questions and teach the lesson, correct an object and see the answer change, stop the
server with Ctrl-C.

Selenium is pointed at /usr/bin/chromedriver explicitly, so that Selenium Manager never tries to
download a browser or a driver; the page fetches nothing from outside either.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import urllib.request

import pytest

from .conftest import free_port, lessons_in

CHROMIUM, DRIVER = "/usr/bin/chromium", "/usr/bin/chromedriver"
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync", "--window-size=1200,900")


def page_left(browser, element, seconds: float = 60) -> None:
    """Wait until the page that held ``element`` is gone (a click's next page has come).

    While the page is being replaced, chromedriver may say so as an unknown error ("does not
    belong to the document") rather than as a stale element: both mean the page is gone.
    """
    from selenium.common.exceptions import WebDriverException
    from selenium.webdriver.support.expected_conditions import staleness_of
    from selenium.webdriver.support.ui import WebDriverWait

    def gone(driver) -> bool:
        try:
            return staleness_of(element)(driver)
        except WebDriverException as exc:
            if "does not belong to the document" in str(exc):
                return True
            raise

    WebDriverWait(browser, seconds).until(gone)


@pytest.fixture(scope="module")
def chromium():
    """One chromium for the module's tests (its start and stop took 2-3 s a test); each test
    gets it with no cookies and its top page (:func:`browser`)."""
    webdriver = pytest.importorskip("selenium.webdriver")
    if not (os.path.exists(CHROMIUM) and os.path.exists(DRIVER)):
        pytest.skip("needs Debian's chromium and chromium-driver (.ci/run installs them)")
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    profile = tempfile.mkdtemp(prefix="coconcepts-chromium-")
    for flag in (*FLAGS, f"--user-data-dir={profile}"):
        options.add_argument(flag)
    driver = webdriver.Chrome(service=Service(executable_path=DRIVER), options=options)
    driver.set_page_load_timeout(60)
    driver.implicitly_wait(15)  # a click's page may still be loading
    yield driver
    driver.quit()
    shutil.rmtree(profile, ignore_errors=True)


@pytest.fixture()
def browser(chromium):
    """The module's chromium as a new person finds it: no cookies of any site (a cookie does not
    tell ports apart, and each test serves on a port of its own), on a blank page."""
    chromium.switch_to.default_content()
    chromium.get("about:blank")
    chromium.execute_cdp_cmd("Network.clearBrowserCookies", {})
    return chromium


@pytest.mark.slow
def test_play_twenty_questions_and_teach_the_lesson_in_a_browser(browser, live):
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import Select

    url, _, files = live
    browser.get(url + "/")
    assert "The objects" in browser.page_source
    assert browser.find_element(By.CSS_SELECTOR, 'img[src="/cloud/box_01"]')  # the point cloud's picture
    browser.find_element(By.LINK_TEXT, "Twenty questions").click()
    for _ in range(25):  # thinking of a box
        browser.implicitly_wait(0)
        questions = browser.find_elements(By.ID, "question")
        browser.implicitly_wait(15)
        if not questions:
            break
        text = questions[0].text
        browser.find_element(By.XPATH, f"//button[text()='{'yes' if 'box' in text else 'no'}']").click()
        page_left(browser, questions[0], 30)  # the next page has come
    assert "It is a box" in browser.find_element(By.ID, "verdict").text
    Select(browser.find_element(By.NAME, "object")).select_by_visible_text("box_02")
    Select(browser.find_element(By.NAME, "pole:hard-soft")).select_by_visible_text("hard")
    browser.find_element(By.NAME, "teacher").send_keys("ann")
    button = browser.find_element(By.XPATH, "//button[text()='Teach me']")
    button.click()
    page_left(browser, button)
    assert "box_02 is a box" in browser.find_element(By.ID, "taught").text
    lessons = lessons_in(files)
    assert list(lessons.objects) == ["box_02"] and lessons.info["meta:game"].tolist() == ["questions"]
    assert lessons.poles.loc["box_02/1", "hard-soft"] == "hard"
    assert lessons.info["meta:teacher"].tolist() == ["ann"] and lessons.info["meta:origin"].tolist() == ["page"]


def shown(browser, by, value, wanted, timeout: float = 60) -> bool:
    """Whether the element's text comes to satisfy ``wanted`` within ``timeout`` seconds.

    Looks the element up afresh each time, so that a page still loading (the element not there
    yet, or found in the document being replaced) is waited out rather than failed on.
    """
    from selenium.common.exceptions import StaleElementReferenceException, TimeoutException
    from selenium.webdriver.support.ui import WebDriverWait

    wait = WebDriverWait(browser, timeout, ignored_exceptions=(StaleElementReferenceException,))
    try:
        return wait.until(lambda b: wanted(b.find_element(by, value).text))
    except TimeoutException:
        return False


@pytest.mark.slow
def test_correct_an_object_and_see_the_answer_change(browser, live):
    from selenium.webdriver.common.by import By

    url, _, _ = live
    browser.get(url + "/object/ball_01")
    assert browser.find_element(By.ID, "noun").text == "ball"
    for _ in range(3):  # a stubborn teacher: this ball is a "sponge", three lessons over
        browser.get(url + "/object/ball_01")
        noun = browser.find_element(By.NAME, "noun")
        noun.clear()
        noun.send_keys("sponge")
        browser.find_element(By.NAME, "new").click()
        teacher = browser.find_element(By.NAME, "teacher")
        if not teacher.get_attribute("value"):  # asked once, then kept in a cookie
            teacher.send_keys("ann")
        button = browser.find_element(By.XPATH, "//button[text()='Teach me']")
        button.click()
        page_left(browser, button)
        # The answer page may still be replacing the form's page: an element found in the
        # document being left goes stale ("does not belong to the document"), so look again.
        assert shown(browser, By.ID, "taught", lambda text: "ball_01 is a sponge" in text)
    browser.find_element(By.PARTIAL_LINK_TEXT, "See ball_01 now").click()
    assert shown(browser, By.ID, "noun", lambda text: text == "sponge")
    assert lessons_in(live[2]).info["meta:teacher"].tolist() == ["ann"] * 3  # the name came from the cookie
    browser.get(url + "/prototype/sponge")  # its relevance picture, a click away
    assert browser.find_element(By.CSS_SELECTOR, ".relevance svg")
    browser.get(url + "/guess?adjectives=hadr")
    assert "did you mean 'hard'" in browser.find_element(By.CLASS_NAME, "error").text


@pytest.mark.slow
def test_two_teachers_disagree_and_one_lesson_is_undone(browser, live):
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import Select

    url, classroom, files = live
    for teacher, pole in (("ann", "hard"), ("bob", "soft")):
        browser.delete_all_cookies()  # another person at the screen
        browser.get(url + "/object/cup_01")
        # The robot's guesses are marked, never chosen for the person.
        assert all(not option.is_selected() or option.get_attribute("value") == ""
                   for option in browser.find_elements(By.CSS_SELECTOR, "select[name='pole:hard-soft'] option"))
        Select(browser.find_element(By.NAME, "pole:hard-soft")).select_by_value(pole)
        browser.find_element(By.NAME, "teacher").send_keys(teacher)
        button = browser.find_element(By.XPATH, "//button[text()='Teach me']")
        button.click()
        page_left(browser, button)
    assert shown(browser, By.ID, "disagrees", lambda text: "ann (lesson 1) says hard" in text)
    assert "cup_01" in {k.lesson.object for k in classroom.kept()} and classroom.disputed() == {"cup_01"}
    # People disagree, so the axis keeps cup_01 out: learned as if no one had said its hardness.
    learned = lessons_in(files).poles
    assert "hard-soft" not in learned.columns or learned["hard-soft"].isna().all()
    browser.get(url + "/object/cup_01")
    assert "People disagree about cup_01" in browser.find_element(By.ID, "disputes").text
    browser.get(url + "/ask")
    assert browser.find_element(By.ID, "first").text == "Tell me about cup_01"  # a third person settles it
    browser.get(url + "/lessons")
    row = browser.find_element(By.ID, "lesson-2")
    assert "ann (lesson 1) says hard" in row.text and "disputed" in row.get_attribute("class")
    row.find_element(By.XPATH, ".//button[text()='Undo']").click()
    assert shown(browser, By.ID, "note", lambda text: "Lesson 2 (cup_01 is a cup) undone" in text)
    assert "undone" in browser.find_element(By.ID, "lesson-2").get_attribute("class")
    assert [k.id for k in classroom.kept(in_force=True)] == [1] and classroom.disputed() == set()
    assert lessons_in(files).poles["hard-soft"].tolist() == ["hard"]


@pytest.mark.slow
def test_serve_stops_cleanly_on_ctrl_c(files):
    script = shutil.which("coconcepts")
    if script is None or sys.platform == "win32":
        pytest.skip("needs the coconcepts console script on a POSIX system")
    port = free_port()
    server = subprocess.Popen(
        [script, "serve", str(files["model"]), "--table", str(files["table"]), "--port", str(port)],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
    )
    try:
        deadline = time.monotonic() + 90
        while True:
            try:
                with urllib.request.urlopen(f"http://127.0.0.1:{port}/", timeout=5) as response:
                    assert response.status == 200
                    break
            except OSError:
                if time.monotonic() > deadline or server.poll() is not None:
                    raise
                time.sleep(0.3)
        server.send_signal(signal.SIGINT)
        output, _ = server.communicate(timeout=30)
    finally:
        if server.poll() is None:
            server.kill()
    assert server.returncode == 0, output
    assert "playing at http://127.0.0.1:" in output and "stopped" in output


@pytest.fixture()
def foreign_site(tmp_path):
    """Another site (another origin: another port of loopback) whose pages post forms to ours."""
    import functools
    import http.server
    import threading

    folder = tmp_path / "foreign"
    folder.mkdir()
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(folder))
    handler.log_message = lambda *args: None
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield folder, f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()


FORGED_FORM = """<!doctype html><html><body>
<form id="f" method="post" action="{target}/teach">
<input name="object" value="box_01"><input name="noun" value="ball"><input name="game" value="describe">
</form><script>document.getElementById("f").submit();</script></body></html>"""


@pytest.mark.slow
@pytest.mark.parametrize("sandboxed", [False, True], ids=["a-foreign-page", "a-sandboxed-frame"])
def test_another_sites_page_cannot_teach_the_robot(browser, live, foreign_site, sandboxed):
    url, classroom, _ = live
    folder, foreign = foreign_site
    (folder / "form.html").write_text(FORGED_FORM.format(target=url))
    # A sandboxed frame (allow-forms, allow-scripts) posts with 'Origin: null'.
    (folder / "frame.html").write_text('<!doctype html><iframe sandbox="allow-forms allow-scripts" '
                                       'src="form.html" style="width:800px;height:400px"></iframe>')
    browser.get(f"{foreign}/{'frame' if sandboxed else 'form'}.html")
    deadline = time.monotonic() + 20
    text = ""
    while time.monotonic() < deadline:
        if sandboxed:
            browser.switch_to.default_content()
            frames = browser.find_elements("tag name", "iframe")
            if frames:
                browser.switch_to.frame(frames[0])
        text = browser.find_element("tag name", "body").text
        if "may not teach" in text:
            break
        time.sleep(0.2)
    assert "a form from another site may not teach this robot" in text
    assert "Origin: null" in text if sandboxed else "Origin: http://127.0.0.1:" in text
    assert classroom.kept() == []
