"""Hold-to-talk in Chromium: a request spoken by espeak-ng is Chromium's fake microphone; the page
records it with MediaRecorder, the server transcribes it (bundled tiny.en), the transcript is
shown and the refinement applied."""

import re
import shutil
import subprocess

import pytest

REQUEST = "move to the bottom left corner touching the tray"


def words(text):
    return re.sub(r"[^a-z ]+", " ", text.lower().replace("-", " ")).split()


@pytest.fixture(scope="module")
def fake_microphone(tmp_path_factory):
    """The request as a 48 kHz mono WAV, with silence after it so the looping fake device does
    not start over while the button is held."""
    if shutil.which("espeak-ng") is None or shutil.which("sox") is None:
        pytest.skip("espeak-ng and sox are needed (apt-get install espeak-ng sox)")
    folder = tmp_path_factory.mktemp("mic")
    raw, wav = folder / "raw.wav", folder / "request.wav"
    subprocess.run(["espeak-ng", "-w", str(raw), REQUEST], check=True, capture_output=True)
    subprocess.run(["sox", "-D", str(raw), "-r", "48000", "-c", "1", "-b", "16", str(wav), "pad", "0.3", "4"],
                   check=True, capture_output=True)
    return wav


def test_spoken_request_is_transcribed_and_applied(launch, live_server, fake_microphone, shot):
    context = launch(["--use-fake-ui-for-media-stream", "--use-fake-device-for-media-stream",
                      f"--use-file-for-fake-audio-capture={fake_microphone}"])
    page = context.new_page()
    page.goto(live_server.url)
    page.wait_for_selector("body[data-ready='1']")
    page.select_option("#example-select", "cleaning-user-study")
    page.click("#example-load")
    page.wait_for_selector("#graph g.bt-node[data-tag='ExecTrajectory']")
    before = page.locator("#poses tbody tr").count()

    page.locator("#mic").scroll_into_view_if_needed()
    box = page.locator("#mic").bounding_box()
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.down()
    page.wait_for_selector("#mic.recording")
    shot(page, "recording", full_page=False)
    page.wait_for_timeout(3300)  # holding the button while the request is spoken (2.7 s)
    page.mouse.up()

    page.wait_for_selector("#transcript:has-text('you said')", timeout=60_000)
    assert words(page.inner_text("#transcript").split(":", 1)[1]) == words(REQUEST)
    page.wait_for_selector("#version-title:has-text('version 1')", timeout=60_000)
    rows = page.locator("#poses tbody tr")
    marked = page.locator("#poses tr.added, #poses tr.changed")
    assert marked.count() >= 1
    last = marked.last
    assert last.locator("select.ip").input_value() == "bottom-left corner"
    assert last.locator("select.vertical").input_value() == "touching"
    assert rows.count() >= before
    shot(page, "applied")
