"""End to end in a real headless Chromium (Debian's, driven by Playwright): type the task,
record the demonstration with the keyboard, answer the questions, read the formula, learn
a policy and watch it. With ``DIALOGUESTL_SCREENSHOTS=DIR`` the main states are saved
there as PNGs (``make screenshots`` writes the README's into ``docs/``)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
from contextlib import contextmanager
from pathlib import Path

import pytest
from playwright import sync_api

from tests.web.conftest import Server, free_port

CHROMIUM = "/usr/bin/chromium"
# Without the networking flags the closed network refuses Chromium's own connections.
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]
SHOTS = os.environ.get("DIALOGUESTL_SCREENSHOTS")

if not Path(CHROMIUM).exists():
    pytest.fail(f"{CHROMIUM} is missing: install Debian's chromium package (.ci/run does)", pytrace=False)


@pytest.fixture(scope="module")
def server(tmp_path_factory, world, language):
    running = Server(tmp_path_factory.mktemp("web") / "sessions.sqlite3", world, language).start()
    yield running.url
    running.stop()


@contextmanager
def browser(url: str):
    profile = tempfile.mkdtemp(prefix="dialoguestl-chromium-")
    with sync_api.sync_playwright() as playwright:
        context = playwright.chromium.launch_persistent_context(
            profile, executable_path=CHROMIUM, headless=True, args=FLAGS, viewport={"width": 1600, "height": 1100})
        page = context.new_page()
        page.goto(url)
        page.wait_for_selector("body[data-ready=true]")
        yield page
        context.close()
    shutil.rmtree(profile, ignore_errors=True)


@pytest.fixture
def page(server):
    with browser(server) as page:
        yield page


def shot(page, name: str, full_page: bool = True) -> None:
    if SHOTS:
        Path(SHOTS).mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(Path(SHOTS) / f"web_{name}.png"), full_page=full_page)


def demonstrate(page, keys: list[str]) -> None:
    page.click("#stage")
    for key in keys:
        page.keyboard.press(key)
    expected = f"{len(keys)} steps"
    sync_api.expect(page.locator("#demo-status")).to_contain_text(expected)


def answer_until_done(page, answers: dict[str, str]) -> list[str]:
    """Answers each question by its widget; returns the questions asked."""
    asked = []
    while not page.locator("#result").is_visible():
        question = page.locator(".message.question").last
        question.wait_for()
        text = question.inner_text().strip()
        asked.append(text)
        if page.locator("#answer-input").count():
            page.fill("#answer-input", answers.get(text, answers["number"]))
            page.keyboard.press("Enter")
        else:
            page.locator("#answer button", has_text=answers.get(text, answers["button"])).first.click()
        page.wait_for_function("n => document.querySelectorAll('.message.person').length > n", arg=len(asked))
    return asked


def test_teach_pick_up_the_purple_cube_with_the_keyboard(page):
    page.fill("#sentence", "Pick up the purple cube")
    demonstrate(page, ["ArrowUp"] * 5 + ["ArrowRight", "p"])
    page.click("#save-positive")
    sync_api.expect(page.locator("#demos li")).to_have_count(1)
    page.click("#start")
    question = page.locator(".message.question").last
    sync_api.expect(question).to_have_text("Within how many seconds should the task be done?")
    page.fill("#answer-input", "-3")
    page.keyboard.press("Enter")
    sync_api.expect(page.locator("#answer-error")).to_contain_text("please give a whole number of seconds")
    shot(page, "question")
    page.fill("#answer-input", "12")
    page.keyboard.press("Enter")

    sync_api.expect(page.locator("#formula")).to_have_text("F[0,12](itemOnRobot(purpleCube))")
    sync_api.expect(page.locator("#english")).to_have_text("Within 12 seconds the robot holds the purple cube.")
    sync_api.expect(page.locator("#plots figure")).to_have_count(1)
    sync_api.expect(page.locator("#sessions li").first).to_contain_text("F[0,12](itemOnRobot(purpleCube))")

    page.reload()  # the session's address brings it back, answers and all
    sync_api.expect(page.locator("#formula")).to_have_text("F[0,12](itemOnRobot(purpleCube))")
    page.click("#new-session")
    sync_api.expect(page.locator("#result")).to_be_hidden()
    page.locator("#sessions li", has_text="Pick up the purple cube").first.click()
    sync_api.expect(page.locator(".message.person").nth(1)).to_have_text("12")
    sync_api.expect(page.locator("#formula")).to_have_text("F[0,12](itemOnRobot(purpleCube))")


def test_teach_the_running_example_and_watch_the_learned_policy(page):
    page.select_option("#setting-lamp", "off")
    page.fill("#sentence", "Turn on the lamp, then pick up the purple cube")
    demonstrate(page, ["ArrowUp"] * 5 + ["ArrowLeft"] * 3 + ["l"] + ["ArrowRight"] * 4 + ["p"])
    page.click("#save-positive")
    page.click("#start")
    asked = answer_until_done(page, {
        "Within how many seconds should the task be done?": "15", "number": "10", "button": "Yes"})
    assert asked[0] == "Within how many seconds should the task be done?"
    sync_api.expect(page.locator("#formula")).to_have_text("F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))")
    english = page.locator("#english").inner_text()
    assert "15 seconds" in english and "lamp" in english and "purple cube" in english
    shot(page, "result")

    page.click("#learn")
    sync_api.expect(page.locator("#policy-progress")).to_be_visible()
    sync_api.expect(page.locator("#cancel")).to_be_visible()
    page.wait_for_function("document.getElementById('policy-progress').value > 0")  # live progress
    shot(page, "training")
    status = page.locator("#policy-status[data-success]")
    status.wait_for(timeout=240_000)
    assert status.get_attribute("data-success") == "true"
    sync_api.expect(status).to_contain_text("satisfies the formula: the task is done after")
    sync_api.expect(page.locator("#policy-picture")).to_be_visible()
    page.wait_for_timeout(3_500)  # let the animation reach the end of the path
    shot(page, "policy")


def test_two_tabs_teach_two_tasks_at_once(page, server):
    other = page.context.new_page()
    other.goto(server)
    other.wait_for_selector("body[data-ready=true]")
    for tab, sentence, keys in ((page, "Pick up the purple cube", ["ArrowUp"] * 5 + ["ArrowRight", "p"]),
                                (other, "Turn off the fire", ["ArrowLeft", "ArrowLeft", "f"])):
        tab.fill("#sentence", sentence)
        demonstrate(tab, keys)
        tab.click("#start")
        sync_api.expect(tab.locator(".message.question")).to_have_count(1)
    for tab, seconds in ((other, "5"), (page, "12")):
        tab.fill("#answer-input", seconds)
        tab.keyboard.press("Enter")
    sync_api.expect(page.locator("#formula")).to_have_text("F[0,12](itemOnRobot(purpleCube))")
    sync_api.expect(other.locator("#formula")).to_have_text("F[0,5](fireOff)")


def test_reloading_mid_dialogue_brings_back_the_task_its_start_and_demonstrations(page):
    assert page.locator("#setting-lamp option:checked").inner_text() == "off (as it starts)"
    page.select_option("#setting-lamp", "on")
    page.fill("#sentence", "Turn off the lamp, then pick up the purple cube")
    demonstrate(page, ["ArrowUp"] * 5 + ["ArrowLeft"] * 3 + ["l"] + ["ArrowRight"] * 4 + ["p"])
    page.click("#save-positive")
    page.click("#start")
    sync_api.expect(page.locator(".message.question")).to_have_count(1)
    page.reload()
    page.wait_for_selector("body[data-ready=true]")
    sync_api.expect(page.locator(".message.question")).to_have_count(1)
    assert page.input_value("#sentence") == "Turn off the lamp, then pick up the purple cube"
    assert page.input_value("#setting-lamp") == "on"
    sync_api.expect(page.locator("#demos li")).to_have_count(1)
    sync_api.expect(page.locator("#demos li")).to_contain_text("14 steps")
    sync_api.expect(page.locator("#sessions li").first).to_contain_text("#")  # its number and time tell it apart


def test_a_demonstration_error_shows_beside_the_world(page):
    page.click("#stage")
    page.keyboard.press("p")  # nothing to pick up here
    error = page.locator("#demo-error")
    sync_api.expect(error).to_have_text("step 1: 'pick:key' at (3, 5): the key is at (0, 5)")
    box, world = error.bounding_box(), page.locator("#world").bounding_box()
    assert 0 <= box["y"] - (world["y"] + world["height"]) < 80 and box["y"] + box["height"] <= 1100


def test_one_step_past_the_task_is_read_and_said(page):
    page.fill("#sentence", "Pick up the purple cube")
    demonstrate(page, ["ArrowUp"] * 5 + ["ArrowRight", "p", "ArrowLeft"])
    page.click("#start")
    page.fill("#answer-input", "12")
    page.keyboard.press("Enter")
    sync_api.expect(page.locator("#formula")).to_have_text("F[0,12](itemOnRobot(purpleCube))")
    sync_api.expect(page.locator(".message.robot", has_text="Note:")).to_contain_text(
        "positive demo 1 goes on 1 step(s) after the task is done (left)")


def test_the_robustness_plot_has_a_time_axis_and_no_overlapping_labels(page):
    page.fill("#sentence", "Turn off the fire")
    demonstrate(page, ["ArrowLeft", "ArrowLeft", "f"])
    page.click("#start")
    page.fill("#answer-input", "5")
    page.keyboard.press("Enter")
    sync_api.expect(page.locator("#plots figure")).to_have_count(1)
    texts = page.evaluate("""() => [...document.querySelectorAll('#plots svg text')].map((t) => {
        const b = t.getBBox(); return {text: t.textContent, x: b.x, y: b.y, w: b.width, h: b.height}; })""")
    assert "time (s)" in [t["text"] for t in texts] and {"0", "1", "2", "3"} <= {t["text"] for t in texts}
    for i, a in enumerate(texts):
        for b in texts[i + 1:]:
            apart = a["x"] + a["w"] <= b["x"] or b["x"] + b["w"] <= a["x"] or a["y"] + a["h"] <= b["y"] or \
                b["y"] + b["h"] <= a["y"]
            assert apart, (a, b)
    sync_api.expect(page.locator("#result")).to_contain_text("time bounds not chosen yet")


class Process:
    """``dialoguestl serve`` as its own process, killed as a machine stops it (no clean-up)."""

    def __init__(self, db: Path) -> None:
        self.db = db
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}/"
        self.process = None

    def start(self) -> Process:
        self.process = subprocess.Popen([sys.executable, "-m", "dialoguestl", "serve", "--port", str(self.port),
                                         "--db", str(self.db)], stderr=subprocess.PIPE, text=True)
        for line in self.process.stderr:
            if "DialogueSTL on http" in line:
                return self
        pytest.fail("the server did not start")

    def kill(self) -> None:
        if self.process is not None and self.process.poll() is None:
            self.process.kill()
            self.process.wait(10)


def test_a_server_restart_is_said_and_training_can_be_retried(tmp_path):
    server = Process(tmp_path / "sessions.sqlite3").start()
    try:
        with browser(server.url) as page:
            page.select_option("#setting-lamp", "off")
            page.fill("#sentence", "Turn on the lamp, then pick up the purple cube")
            demonstrate(page, ["ArrowUp"] * 5 + ["ArrowLeft"] * 3 + ["l"] + ["ArrowRight"] * 4 + ["p"])
            page.click("#start")
            answer_until_done(page, {"Within how many seconds should the task be done?": "15", "number": "10",
                                     "button": "Yes"})
            page.click("#learn")
            sync_api.expect(page.locator("#cancel")).to_be_visible()
            server.kill()  # mid-training
            sync_api.expect(page.locator("#offline")).to_be_visible(timeout=10_000)
            page.evaluate("window.scrollTo(0, 0)")
            shot(page, "offline", full_page=False)  # the banner sits at the top of the window
            server.start()
            sync_api.expect(page.locator("#offline")).to_be_hidden(timeout=10_000)
            status = page.locator("#policy-status")
            sync_api.expect(status).to_contain_text("Training was interrupted", timeout=10_000)
            sync_api.expect(page.locator("#policy-progress")).to_be_hidden()
            sync_api.expect(page.locator("#learn")).to_have_text("Learn again")
            page.click("#learn")
            sync_api.expect(page.locator("#cancel")).to_be_visible()
            page.click("#cancel")
            sync_api.expect(page.locator("#learn")).to_have_text("Learn again")
    finally:
        server.kill()


def test_teach_a_task_in_the_drone_world_from_its_file(tmp_path):
    """The page on a world file: its settings (the drone starts in no room), its floors in
    one picture, flying up with PageUp, and a dialogue with no time question."""
    from dialoguestl.domain import load_domain
    from dialoguestl.nl import language_for

    drone = load_domain("drone")
    running = Server(tmp_path / "sessions.sqlite3", drone, language_for(drone)).start()
    try:
        with browser(running.url) as page:
            assert page.locator("#setting-room option:checked").inner_text() == "(none, as it starts)"
            assert page.locator("#setting-floor option:checked").inner_text() == "1 (as it starts)"
            page.fill("#sentence", "fly up to the second floor")
            demonstrate(page, ["ArrowUp", "PageUp"])
            page.click("#start")
            sync_api.expect(page.locator("#formula")).to_have_text("F[0,inf](robotOnFloor(2))")
            assert page.locator(".message.question").count() == 0
            # the three floors side by side are drawn large enough to read, not shrunk into one column
            shown, natural = page.evaluate("() => [document.getElementById('world').width, "
                                           "document.getElementById('world').naturalWidth]")
            assert shown >= 0.7 * natural, (shown, natural)
            ticks = page.evaluate("() => [...document.querySelectorAll('#plots svg text')].map((t) => t.textContent)")
            assert "0.5" not in ticks and {"0", "1", "2"} <= set(ticks)  # whole steps only
            assert page.locator("#ruled-out-untimed").is_visible() and page.locator("#ruled-out-timed").is_hidden()
            assert "tau" not in page.locator("#ruled-out ul").inner_text()
    finally:
        running.stop()


def test_a_time_question_takes_no_limit_typed_or_pressed(page):
    page.fill("#sentence", "Pick up the purple cube")
    demonstrate(page, ["ArrowUp"] * 5 + ["ArrowRight", "p"])
    page.click("#start")
    sync_api.expect(page.locator("#answer button", has_text="does not apply")).to_be_visible()
    page.fill("#answer-input", "no limit")  # the box takes words, which its hint offers
    page.keyboard.press("Enter")
    sync_api.expect(page.locator("#formula")).to_have_text("F[0,inf](itemOnRobot(purpleCube))")
    page.click("#new-session")
    page.fill("#sentence", "Turn off the fire")
    demonstrate(page, ["ArrowLeft", "ArrowLeft", "f"])
    page.click("#start")
    page.locator("#answer button", has_text="no limit").click()
    sync_api.expect(page.locator("#formula")).to_have_text("F[0,inf](fireOff)")


def test_reconnecting_keeps_what_was_edited_while_the_server_was_away(tmp_path, world, language):
    running = Server(tmp_path / "sessions.sqlite3", world, language).start()
    try:
        with browser(running.url) as page:
            page.fill("#sentence", "Pick up the purple cube")
            demonstrate(page, ["ArrowUp"] * 5 + ["ArrowRight", "p"])
            page.click("#save-positive")
            page.click("#start")
            page.fill("#answer-input", "12")
            page.keyboard.press("Enter")
            sync_api.expect(page.locator("#formula")).to_have_text("F[0,12](itemOnRobot(purpleCube))")
            running.stop()
            page.click("#learn")  # no answer: the page says the server is away
            sync_api.expect(page.locator("#offline")).to_be_visible(timeout=10_000)
            page.fill("#sentence", "Pick up the green cube")  # edited meanwhile
            page.select_option("#setting-lamp", "on")
            page.locator("#demos li button", has_text="Remove").click()
            running.start()
            sync_api.expect(page.locator("#offline")).to_be_hidden(timeout=10_000)
            page.wait_for_timeout(500)  # the session view the reconnect fetches is shown by now
            assert page.input_value("#sentence") == "Pick up the green cube"
            assert page.input_value("#setting-lamp") == "on"
            sync_api.expect(page.locator("#demos li")).to_have_count(0)
            sync_api.expect(page.locator("#formula")).to_have_text("F[0,12](itemOnRobot(purpleCube))")
    finally:
        running.stop()
