"""End to end in headless Chromium: token, world, a two-errand conversation (a clarification and a preference,
then a second errand from where the robot stopped), both paths drawn in order and the robot's marker moved.

Needs /usr/bin/chromium, /usr/bin/chromedriver and selenium; skipped cleanly without them. The screenshot
goes to out/artifacts/server_browser.png.
"""

from __future__ import annotations

import socket
import threading
import time
from pathlib import Path

import pytest

CHROMIUM = Path("/usr/bin/chromium")
CHROMEDRIVER = Path("/usr/bin/chromedriver")
ARTIFACTS = Path(__file__).resolve().parents[2] / "out" / "artifacts"
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run", "--window-size=1400,900")

pytestmark = pytest.mark.skipif(not (CHROMIUM.exists() and CHROMEDRIVER.exists()),
                                reason="headless browser test needs /usr/bin/chromium and /usr/bin/chromedriver "
                                       "(apt-get install -y chromium chromium-driver)")


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


@pytest.fixture
def server(tmp_path, detector, translator):
    """A real uvicorn server on loopback, in a thread, with a fresh SQLite database."""
    import uvicorn

    from clarinav.server import ServerSettings, create_app

    settings = ServerSettings(database=str(tmp_path / "server.sqlite3"), worlds=Path(__file__).parents[2] / "worlds",
                              warm_up=False)
    app = create_app(settings, detector=detector, translator=translator)
    port = _free_port()
    runner = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning"))
    thread = threading.Thread(target=runner.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 30
    while not runner.started:
        assert time.monotonic() < deadline and thread.is_alive(), "uvicorn did not start"
        time.sleep(0.05)
    try:
        yield app, f"http://127.0.0.1:{port}"
    finally:
        runner.should_exit = True
        thread.join(timeout=10)


@pytest.fixture
def browser(tmp_path):
    webdriver = pytest.importorskip("selenium.webdriver", reason="pip install 'selenium>=4,<5'")
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = str(CHROMIUM)
    for flag in (*FLAGS, f"--user-data-dir={tmp_path / 'chromium-profile'}"):
        options.add_argument(flag)
    driver = webdriver.Chrome(options=options, service=Service(executable_path=str(CHROMEDRIVER)))
    try:
        yield driver
    finally:
        driver.quit()


def test_the_page_runs_a_dialog_and_draws_the_path(server, browser):
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support import expected_conditions as until
    from selenium.webdriver.support.ui import WebDriverWait

    app, url = server
    _, token = app.state.services.database.add_user("alice")
    wait = WebDriverWait(browser, 30)
    browser.get(url)
    browser.find_element(By.ID, "token").send_keys(token)
    browser.find_element(By.CSS_SELECTOR, "#login button").click()
    wait.until(lambda b: b.find_element(By.ID, "map").get_attribute("data-world") == "paper")
    drawn = {p.get_attribute("data-id") for p in browser.find_elements(By.CSS_SELECTOR, "#map polygon.region")}
    assert drawn == {"hall", "start_area", "red_room", "green_room", "blue_room"}
    assert "red room" in [t.text for t in browser.find_elements(By.CSS_SELECTOR, "#map text.label")]

    def answer(choice: str, kind: str) -> None:
        wait.until(lambda b: (b.find_elements(By.CSS_SELECTOR, "#transcript li.question") or [None])[-1]
                   is not None and b.find_elements(By.CSS_SELECTOR, "#transcript li.question")[-1]
                   .get_attribute("data-kind") == kind and b.find_elements(By.CSS_SELECTOR, "#options button"))
        buttons = {b.text: b for b in browser.find_elements(By.CSS_SELECTOR, "#options button")}
        assert choice in buttons, buttons.keys()
        buttons[choice].click()

    browser.find_element(By.ID, "message").send_keys("Go to the room, then my favourite room, and avoid the blue room")
    browser.find_element(By.CSS_SELECTOR, "#say button").click()
    answer("green room", "clarify")
    answer("red room", "preference")
    answer("yes", "confirm")
    wait.until(lambda b: b.find_element(By.ID, "map").get_attribute("data-path") == "drawn")

    spec = browser.find_element(By.CSS_SELECTOR, "#transcript li.spec").text
    assert "LTL:" in spec and "green_room" in spec and "red_room" in spec and "blue_room" in spec
    points = browser.find_element(By.ID, "plan-path").get_attribute("points").split()
    assert len(points) >= 2
    robot = browser.find_element(By.ID, "robot")
    end = [float(v) for v in points[-1].split(",")]
    assert abs(float(robot.get_attribute("cx")) - end[0]) < 1 and abs(float(robot.get_attribute("cy")) - end[1]) < 1
    assert robot.get_attribute("data-region") == "red_room"
    assert "red room" in browser.find_element(By.ID, "robot-place").text
    wait.until(until.text_to_be_present_in_element((By.ID, "preferences"), "red_room"))
    assert "Path:" in browser.find_element(By.ID, "plan-summary").text

    browser.find_element(By.ID, "message").send_keys("Now go to the blue room")
    browser.find_element(By.CSS_SELECTOR, "#say button").click()
    answer("yes", "confirm")
    wait.until(lambda b: b.find_element(By.ID, "map").get_attribute("data-plans") == "2"
               and b.find_element(By.ID, "map").get_attribute("data-path") == "drawn")
    second = browser.find_element(By.ID, "plan-path").get_attribute("points").split()
    assert second[0] == points[-1], "the second errand starts where the first one ended"
    assert len(browser.find_elements(By.CSS_SELECTOR, "#map polyline.plan")) == 2
    assert len(browser.find_elements(By.CSS_SELECTOR, "#map polyline.plan.earlier")) == 1
    moved = [float(robot.get_attribute("cx")), float(robot.get_attribute("cy"))]
    assert abs(moved[0] - end[0]) + abs(moved[1] - end[1]) > 10, "the robot marker moved"
    assert robot.get_attribute("data-region") == "blue_room"
    listed = [item.text for item in browser.find_elements(By.CSS_SELECTOR, "#plans li")]
    assert len(listed) == 2 and listed[0].endswith(" m") and "blue room" in listed[1]
    assert "finished" not in browser.find_element(By.ID, "status").text

    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    shot = ARTIFACTS / "server_browser.png"
    assert browser.save_screenshot(str(shot)) and shot.stat().st_size > 10_000
