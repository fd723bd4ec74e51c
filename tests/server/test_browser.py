"""End to end in a real browser: the real server on the real default model, headless Chromium
(Debian's chromium + chromium-driver) driven by Selenium. Types a command, submits it, and checks
that the page shows the commands and the part it did not do, the steps are done and the drawn
robot reached the kitchen.
The screenshot is kept in out/artifacts/ (CI keeps it as the test artifact)."""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import pytest

from tests.conftest import REPO

CHROMIUM, DRIVER = shutil.which("chromium") or "/usr/bin/chromium", shutil.which("chromedriver") or "/usr/bin/chromedriver"
ARTIFACTS = Path(os.environ.get("ROSGPT_ARTIFACTS", REPO / "out" / "artifacts"))

pytestmark = pytest.mark.slow


def _need_browser():
    if Path(CHROMIUM).exists() and Path(DRIVER).exists():
        return
    msg = "Debian chromium + chromium-driver are not installed (apt-get install chromium chromium-driver)"
    if os.environ.get("ROSGPT_REQUIRE_BROWSER"):
        pytest.fail(msg)  # CI installs them; a missing browser there is a failure, not a skip
    pytest.skip(msg)


@pytest.fixture(scope="module")
def browser():
    _need_browser()
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    opts = webdriver.ChromeOptions()
    opts.binary_location = CHROMIUM
    for a in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
              "--disable-dev-shm-usage", "--window-size=1400,1000"):
        opts.add_argument(a)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(DRIVER), options=opts)
    yield driver
    driver.quit()


def test_type_a_command_and_watch_the_robot_drive(real_server, browser):
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support import expected_conditions as EC
    from selenium.webdriver.support.ui import WebDriverWait

    browser.get(real_server.url + "/")
    wait = WebDriverWait(browser, 120)
    wait.until(EC.text_to_be_present_in_element((By.ID, "health"), "ready"))
    canvas = browser.find_element(By.ID, "canvas")
    wait.until(lambda d: canvas.get_attribute("data-robot-x") is not None)
    start = (float(canvas.get_attribute("data-robot-x")), float(canvas.get_attribute("data-robot-y")))

    box = browser.find_element(By.ID, "command")
    box.clear()
    box.send_keys("Go to the kitchen and take a photo")  # the second part is no action: said, not done
    browser.find_element(By.ID, "send").click()
    wait.until(lambda d: "go_to_goal" in d.find_element(By.ID, "commands").text)
    wait.until(lambda d: canvas.get_attribute("data-animation") == "done")

    shown = json.loads(browser.find_element(By.ID, "commands").text)
    assert shown == [{"action": "go_to_goal", "params": {"location": {"type": "str", "value": "kitchen"}}}]
    rows = browser.find_elements(By.CSS_SELECTOR, "#steps tbody tr")
    assert [r.get_attribute("data-status") for r in rows] == ["done"]
    dropped = [li.text for li in browser.find_elements(By.CSS_SELECTOR, "#dropped li")]
    assert dropped == ["not done: take a photo (no such action)"]
    end = (float(canvas.get_attribute("data-robot-x")), float(canvas.get_attribute("data-robot-y")))
    world = real_server.app.state.worker.obj.ontology.world
    kitchen = world.resolve("kitchen")
    assert abs(end[0] - kitchen.x) < 0.3 and abs(end[1] - kitchen.y) < 0.3, (start, end)
    assert abs(end[0] - start[0]) + abs(end[1] - start[1]) > 3  # the robot really moved across the house
    assert "final pose" in browser.find_element(By.ID, "final-pose").text
    errors = [e for e in browser.get_log("browser") if e["level"] == "SEVERE"]
    assert errors == []
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    assert browser.save_screenshot(str(ARTIFACTS / "web_page_go_to_kitchen.png"))


def test_bad_input_shows_a_message_in_the_page(real_server, browser):
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait

    browser.get(real_server.url + "/")
    wait = WebDriverWait(browser, 60)
    wait.until(lambda d: d.find_element(By.ID, "send").is_enabled())
    browser.execute_script("document.getElementById('command').removeAttribute('maxlength')")
    box = browser.find_element(By.ID, "command")
    box.clear()
    browser.execute_script("document.getElementById('command').value = 'x'.repeat(1200)")
    browser.find_element(By.ID, "send").click()
    wait.until(lambda d: "413" in d.find_element(By.ID, "status").text)
    assert "limit is 1000" in browser.find_element(By.ID, "status").text


def test_pick_another_robot_and_run_a_command_list_for_it(real_server, browser):
    """The robot selector redraws that robot's world; a JSON command list runs in its simulator:
    the drone climbs (the canvas shows its altitude), the arm moves its shoulder (its links drawn)."""
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import Select, WebDriverWait

    browser.get_log("browser")  # the log so far is the earlier tests' (the 413 one's refusal)
    browser.get(real_server.url + "/")
    wait = WebDriverWait(browser, 120)
    wait.until(lambda d: d.find_element(By.ID, "send").is_enabled())
    canvas = browser.find_element(By.ID, "canvas")
    wait.until(lambda d: canvas.get_attribute("data-robot") == "ground_robot")

    def run(robot, commands):
        Select(browser.find_element(By.ID, "robot")).select_by_value(robot)
        wait.until(lambda d: canvas.get_attribute("data-robot") == robot)
        browser.execute_script("document.getElementById('command').value = arguments[0]", json.dumps(commands))
        browser.find_element(By.ID, "send").click()
        wait.until(lambda d: "ran the command list" in d.find_element(By.ID, "status").text)
        wait.until(lambda d: canvas.get_attribute("data-animation") == "done")
        return [r.get_attribute("data-status") for r in browser.find_elements(By.CSS_SELECTOR, "#steps tbody tr")]

    up = {"action": "fly", "params": {"speed": 3, "altitude": 30, "direction": {"type": "str", "value": "up"},
                                      "duration": None}}
    assert run("uav", [up]) == ["done"]
    assert float(canvas.get_attribute("data-altitude")) == pytest.approx(30, abs=0.1)
    assert "altitude 30.0 m" in browser.find_element(By.ID, "final-pose").text
    shoulder = {"action": "move_joint", "params": {"joint_name": {"type": "str", "value": "shoulder"},
                                                   "angle": {"type": "float", "value": 30},
                                                   "direction": {"type": "str", "value": "down"},
                                                   "speed": {"type": "float", "value": 30}}}
    assert run("robotic_arm", [shoulder]) == ["done"]
    assert float(canvas.get_attribute("data-arm-x")) > 0.3  # the fingertips moved forward and down
    errors = [e for e in browser.get_log("browser") if e["level"] == "SEVERE"]
    assert errors == []
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    assert browser.save_screenshot(str(ARTIFACTS / "web_page_robotic_arm.png"))


def test_choose_a_language_and_the_page_speaks_it(real_server, browser):
    """The language selector: the page's labels and messages in that language, its speech
    recognition listening for it (the recogniser's lang), no note that the model does not read it
    (the default model's language_model reads Spanish), an English command still answered with
    the page in Spanish, and the choice kept when the page is opened again."""
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import Select, WebDriverWait

    browser.get(real_server.url + "/")
    wait = WebDriverWait(browser, 120)
    wait.until(lambda d: d.find_element(By.ID, "send").is_enabled())
    assert browser.find_element(By.ID, "send").text == "Send" and browser.find_element(By.ID, "lang-note").text == ""
    Select(browser.find_element(By.ID, "lang")).select_by_value("es")
    assert browser.find_element(By.ID, "send").text == "Enviar"
    assert browser.execute_script("return document.documentElement.lang") == "es"
    assert browser.find_element(By.ID, "command").get_attribute("placeholder").startswith("Ve a la cocina")
    mic = browser.find_element(By.ID, "mic")
    if mic.is_enabled():  # where the browser has speech recognition: it now listens for Spanish
        assert mic.get_attribute("data-lang") == "es-ES"
    else:
        assert "navegador" in browser.find_element(By.ID, "mic-status").text
    assert browser.find_element(By.ID, "lang-note").text == ""  # /healthz: the robot's model reads es
    assert browser.find_element(By.ID, "health").text.startswith("listo")

    box = browser.find_element(By.ID, "command")
    box.clear()
    box.send_keys("Go to the kitchen and take a photo")
    browser.find_element(By.ID, "send").click()
    wait.until(lambda d: d.find_element(By.ID, "status").text.startswith("traducido en"))
    dropped = [li.text for li in browser.find_elements(By.CSS_SELECTOR, "#dropped li")]
    assert dropped == ["no hecho: take a photo (no such action)"]
    wait.until(lambda d: d.find_element(By.ID, "final-pose").text.startswith("posición final"))
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    assert browser.save_screenshot(str(ARTIFACTS / "web_page_spanish.png"))

    browser.get(real_server.url + "/")  # opened again: still Spanish
    wait.until(lambda d: d.find_element(By.ID, "send").text == "Enviar")
    Select(browser.find_element(By.ID, "lang")).select_by_value("en")  # the later tests read English
    assert browser.find_element(By.ID, "send").text == "Send"
    errors = [e for e in browser.get_log("browser") if e["level"] == "SEVERE"]
    assert errors == []
