"""The whole page in Chromium, as a daily tool: load the cleaning example, talk to it (Enter sends
and clears; answers, questions with alternatives, cancel), rate, undo, edit a pose in the table
(field-level errors, unsaved-edit guard), verify in the twin (states, progress beside the button,
readable metrics, plots that open large, plotly only when the 3D view opens), export (warning
for an unverified or failing plan), a stale tab (409), reload; axe-core on the main states; the
phone layout; and the screenshots of docs/img/."""

import importlib.util
import os
from pathlib import Path

import pytest

from conftest import axe_violations
from mi_dots import dot_centres
from replan import bt
from replan.examples import example

REQUEST = "From step 2 to step 5 the sponge should be touching the tray"
ROOT = Path(__file__).resolve().parents[2]
DOCS_IMG = ROOT / "docs" / "img" if os.environ.get("REPLAN_UPDATE_DOCS_IMG") == "1" else ROOT / "artifacts" / "docs-img"
"""The docs' screenshots are rewritten only on purpose (REPLAN_UPDATE_DOCS_IMG=1), else they go to artifacts/."""
DESKTOP = {"width": 1440, "height": 900}
PHONE = {"width": 390, "height": 844}


@pytest.fixture(scope="module")
def context(launch):
    return launch()


@pytest.fixture(scope="module")
def page(context, live_server):
    context.grant_permissions(["clipboard-read", "clipboard-write"], origin=live_server.url)
    page = context.new_page()
    page.set_viewport_size(DESKTOP)
    page.errors = []
    page.on("pageerror", lambda e: page.errors.append(str(e)))
    page.goto(live_server.url)
    page.wait_for_selector("body[data-ready='1']")
    return page


def verticals(page):
    return page.eval_on_selector_all("#poses select.vertical", "els => els.map(e => e.value)")


def assert_accessible(page, axe_js, state):
    bad = axe_violations(page, axe_js)
    assert bad == [], f"axe-core, {state}: {bad}"


def docs_shot(page, name, full_page=False):
    DOCS_IMG.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(DOCS_IMG / name), full_page=full_page)


def no_overflow(page):
    return page.evaluate("document.documentElement.scrollWidth")


def test_start_page_is_accessible_and_fits_a_phone(page, axe_js, shot):
    assert page.locator("a.skip[href='#conversation']").count() == 1
    assert_accessible(page, axe_js, "start")
    page.set_viewport_size(PHONE)
    assert no_overflow(page) <= 390
    page.set_viewport_size(DESKTOP)
    shot(page, "start")
    assert page.evaluate("typeof window.Plotly") == "undefined", "plotly is loaded only for the 3D view"


def test_conversation_refine_rate_undo_and_table(page, axe_js, shot):
    page.select_option("#example-select", "cleaning-vision")
    page.click("#example-load")
    page.wait_for_selector("#graph g.bt-node[data-tag='ExecTrajectory']")
    assert page.locator("#start").get_attribute("open") is None, "the Start card folds once a session is open"
    assert page.is_disabled("#undo"), "nothing to undo at version 0"
    assert page.locator("#rate-buttons").is_hidden(), "the start plan was made by no request: nothing to rate"
    assert page.inner_text("#verify-state") == "not verified"
    assert_accessible(page, axe_js, "plan open")
    page.set_viewport_size(PHONE)
    assert no_overflow(page) <= 390
    page.set_viewport_size(DESKTOP)

    page.reload()
    page.wait_for_selector("#graph g.bt-node[data-tag='ExecTrajectory']")
    page.keyboard.press("Tab")
    assert page.evaluate("document.activeElement.className") == "skip"
    page.keyboard.press("Enter")
    assert page.evaluate("document.activeElement.id") == "conversation"
    page.keyboard.press("Tab")
    assert page.evaluate("document.activeElement.id") == "request", "one Tab from the skip link to the box"
    page.keyboard.type("From step 2 to step 5")
    page.keyboard.press("Shift+Enter")
    page.keyboard.type("the sponge should be touching the tray")
    assert page.input_value("#request") == "From step 2 to step 5\nthe sponge should be touching the tray"
    page.keyboard.press("Enter")
    page.wait_for_selector("#version-title:has-text('version 1')")
    assert page.input_value("#request") == "", "the box clears after sending"
    turn = page.locator("#chat li.turn[data-kind]").last
    assert turn.get_attribute("data-kind") == "applied"
    assert "Done · version 1" in turn.inner_text() and "TP2: vertical above -> touching" in turn.inner_text()
    assert verticals(page) == ["above", "touching", "touching", "touching", "touching"]
    assert page.eval_on_selector_all("#poses tr.changed", "rs => rs.map(r => r.dataset.index)") == ["2", "3", "4", "5"]
    assert page.locator("#graph rect.port-changed").count() == 5
    assert not page.is_disabled("#undo") and page.locator("#rate-buttons").is_visible()
    assert_accessible(page, axe_js, "after refinement")
    shot(page, "refined")

    page.fill("#request", "please make the robot dance the tango")
    page.keyboard.press("Enter")
    page.wait_for_function("document.querySelectorAll('#chat li.turn[data-kind]').length === 2")
    failed = page.locator("#chat li.turn[data-kind]").last
    assert failed.get_attribute("data-kind") in ("failed", "no-change", "question", "refused")
    assert page.inner_text("#version-title").startswith("version 1"), "a request that changed nothing makes no version"

    page.click("button.rate[data-rating='partly']")
    page.wait_for_selector("button.rate.chosen[data-rating='partly']")
    page.click("#undo")
    page.wait_for_selector("#version-title:has-text('version 2')")
    assert verticals(page) == ["above", "above", "below", "above", "below"]

    row = page.locator("#poses tr[data-index='3']")
    row.locator("input.angle").fill("999")
    row.locator("button.apply").click()
    page.wait_for_selector("#poses tr[data-index='3'] input.angle[aria-invalid='true']")
    error = row.locator(".field-error").inner_text()
    assert "angle" in error and "[object Object]" not in error
    assert page.inner_text("#version-title").startswith("version 2")

    row.locator("input.angle").fill("0")
    row.locator("select.ip").select_option("top-left corner")
    page.once("dialog", lambda d: (page.dialog_texts.append(d.message), d.dismiss()))
    page.dialog_texts = []
    page.fill("#request", "make it faster")
    page.keyboard.press("Enter")
    assert page.dialog_texts and "not applied" in page.dialog_texts[0], "unsaved table edits are not dropped silently"
    assert page.input_value("#poses tr[data-index='3'] select.ip") == "top-left corner"
    page.fill("#request", "")
    row.locator("button.apply").click()
    page.wait_for_selector("#version-title:has-text('version 3')")
    assert page.eval_on_selector_all("#poses tr.changed", "rs => rs.map(r => r.dataset.index)") == ["3"]
    assert page.locator("#chat li.turn[data-kind]").last.locator(".who").inner_text() == "table edit"
    assert page.errors == []


def test_question_with_alternatives_and_cancel(page, live_server):
    token = page.evaluate("fetch('/api/info').then(r => r.json()).then(i => i.token)")

    def backend(name):
        page.evaluate("""([name, token]) => fetch('/api/settings', {method: 'PUT',
            headers: {'Content-Type': 'application/json', 'X-Replan-Token': token},
            body: JSON.stringify({backend: name, timeout_s: 60})})""", [name, token])

    backend("asker")
    page.reload()
    page.wait_for_selector("body[data-ready='1']")
    before = page.locator("#chat li.turn[data-kind]").count()
    page.fill("#request", "make the wobbly bit touch")
    page.keyboard.press("Enter")
    page.wait_for_function(f"document.querySelectorAll('#chat li.turn[data-kind]').length === {before + 1}")
    turn = page.locator("#chat li.turn[data-kind]").last
    assert turn.get_attribute("data-kind") == "question"
    assert "Which steps should touch the tray?" in turn.inner_text() and "the wobbly bit" in turn.inner_text()
    head = page.inner_text("#version-title")
    turn.locator("button.alternative", has_text="make only step 2 touching the tray").click()
    page.wait_for_function(f"document.querySelectorAll('#chat li.turn[data-kind]').length === {before + 2}")
    page.wait_for_selector("#version-title:has-text('version 4')")
    assert head.startswith("version 3")
    assert page.locator("#chat li.turn[data-kind]").last.get_attribute("data-kind") == "applied"
    stored = page.evaluate("""fetch('/api/sessions/' + new URLSearchParams(location.search).get('session'))
        .then(r => r.json()).then(s => s.conversation.slice(-2).map(t => [t.kind, t.id, t.answers]))""")
    assert stored[0][0] == "question" and stored[1][:1] == ["applied"] and stored[1][2] == stored[0][1]

    backend("slow")
    page.reload()
    page.wait_for_selector("body[data-ready='1']")
    page.fill("#request", "think about it")
    page.keyboard.press("Enter")
    page.wait_for_selector("#chat li.thinking")
    assert page.is_visible("#cancel") and "thinking" in page.inner_text("#status")
    page.click("#cancel")
    page.wait_for_selector("#chat li.turn[data-kind='cancelled']")
    assert not page.is_disabled("#send") and page.locator("#chat li.thinking").count() == 0
    backend("interpreter")
    page.reload()
    page.wait_for_selector("body[data-ready='1']")


def test_stale_tab_gets_a_clear_409(page, context):
    other = context.new_page()
    other.goto(page.url)
    other.wait_for_selector("#graph g.bt-node[data-tag='ExecTrajectory']")
    page.click("#undo")
    page.wait_for_selector("#version-title:has-text('version 5')")
    other.click("#undo")
    other.wait_for_selector("#toast:not([hidden])")
    assert "changed in another tab" in other.inner_text("#toast") and "reload" in other.inner_text("#toast")
    other.evaluate("document.getElementById('toast').textContent = ''")
    other.fill("#request", REQUEST)
    other.keyboard.press("Enter")
    other.wait_for_function("document.getElementById('toast').textContent.includes('another tab')")
    assert other.input_value("#request") == REQUEST, "nothing was stored: the words stay in the box"
    other.close()


def test_verify_states_metrics_plots_export_and_reload(page, axe_js, shot, tmp_path):
    page.fill("#request", REQUEST)
    page.keyboard.press("Enter")
    page.wait_for_selector("#version-title:has-text('version 6')")
    dialog = page.locator("#export-warning")
    page.click("#dl-exe")
    page.wait_for_selector("#export-warning[open]")
    assert "not been verified" in dialog.inner_text()
    page.click("#export-warning button[value='cancel']")

    # the twin's choice next to Verify, labelled; the arm is offered disabled, with the reason,
    # where franky-sim is missing; the fast floating gripper is the default
    choice = page.get_by_role("combobox", name="held by")
    labels = choice.locator("option").all_inner_texts()
    has_arm = importlib.util.find_spec("franky_sim") is not None
    assert labels == ["floating gripper (fast)", "FR3 arm" if has_arm else "FR3 arm (unavailable)"]
    assert choice.input_value() == "gripper"
    assert page.is_disabled("#verify-robot option[value='fr3']") is not has_arm
    if not has_arm:
        assert "franky-sim" in page.inner_text("#verify-robot-note")
    page.click("#verify-btn")
    page.wait_for_selector("#verify-progress:not([hidden])")
    assert page.is_disabled("#verify-btn") and page.is_disabled("#verify-robot")
    page.wait_for_selector("#verdict.pass, #verdict.fail", timeout=90_000)
    verdict = page.inner_text("#verdict")
    assert "(version 6)" in verdict
    assert page.inner_text("#verify-state") in ("verified: PASS", "verified: FAIL")
    names = page.eval_on_selector_all("#metrics th", "ths => ths.map(t => t.textContent)")
    assert "peak contact force" in names and "surface wiped" in names
    assert "poured" not in names, "a wiping plan shows no pouring metrics"
    assert all("_" not in n for n in names)
    assert "N" in page.inner_text("#metrics tr[data-metric='peak_force_n'] td")
    assert page.evaluate("typeof window.Plotly") == "undefined"
    page.click("#view3d summary")
    page.wait_for_selector("#traj3d.js-plotly-plot .main-svg", timeout=60_000)
    page.locator("#plots button.plot").first.click()
    page.wait_for_selector("#plot-dialog[open]")
    width = page.evaluate("document.getElementById('plot-large').getBoundingClientRect().width")
    thumb = page.evaluate("document.querySelector('#plots img').getBoundingClientRect().width")
    assert width > 1.5 * thumb
    page.keyboard.press("Escape")
    assert_accessible(page, axe_js, "after verification")
    page.locator("#view3d summary").click()
    shot(page, "verified")

    if "FAIL" in verdict:
        page.click("#dl-exe")
        page.wait_for_selector("#export-warning[open]")
        assert "FAILS" in dialog.inner_text()
        with page.expect_download() as info:
            page.click("#export-anyway")
    else:
        with page.expect_download() as info:
            page.click("#dl-exe")
    path = tmp_path / "plan.exe.xml"
    info.value.save_as(path)
    exe = bt.load(path)
    assert exe.is_numeric and info.value.suggested_filename == "cleaning-vision-v6.exe.xml"
    vision = example("cleaning-vision").exe.trajectories()[0][1].waypoints
    assert exe.trajectories()[0][1].waypoints[2].target.matrix[2, 3] == pytest.approx(0.0)
    assert exe.trajectories()[0][1].waypoints[0].target == vision[0].target
    page.click("#copy-sem")
    page.wait_for_selector("#toast.info")
    assert bt.loads(page.evaluate("navigator.clipboard.readText()")).trajectories()[0][1].waypoints[1].target.vertical \
        == "touching"

    page.select_option("#compare-select", "0")
    page.wait_for_selector("#compare:not([hidden]) .compare-cols")
    assert "vertical above -> touching" in page.inner_text("#compare")

    state = (page.inner_text("#version-title"), verticals(page), page.inner_text("#versions tbody"))
    page.reload()
    page.wait_for_selector("#verdict.pass, #verdict.fail")
    assert (page.inner_text("#version-title"), verticals(page), page.inner_text("#versions tbody")) == state
    assert page.inner_text("#verdict") == verdict
    page.click("#undo")
    page.wait_for_selector("#version-title:has-text('version 7')")
    assert page.inner_text("#verify-state").startswith(("out of date", "not verified"))
    assert page.errors == []


def test_a_twin_failure_marks_the_tp_it_names(page):
    page.evaluate("document.getElementById('history').open = true")
    page.click("#versions tr[data-version='0'] button.restore")
    page.wait_for_selector("#version-title:has-text('version 8')")
    page.click("#verify-btn")
    page.wait_for_selector("#verdict.fail", timeout=90_000)
    assert page.inner_text("#verify-state") == "verified: FAIL"
    failed = page.eval_on_selector_all("#poses tr.tp-failed", "rs => rs.map(r => r.dataset.index)")
    assert failed == ["3", "5"], "the twin names TP3 (contact lost) and TP5 (force)"
    page.click("#reasons button.link:has-text('show TP5')")
    assert page.locator("#graph g.port.highlight[data-port='target-pose_5']").count() == 1
    page.click("#dl-sem")
    page.wait_for_selector("#export-warning[open]")
    assert "FAILS" in page.inner_text("#export-warning")
    page.click("#export-warning button[value='cancel']")


def test_page_ready_time(context, live_server, page):
    """The time to interactive with a session open, printed for the notes (the target lives in
    benchmarks/web.py, not here)."""
    sid = page.evaluate("new URL(location.href).searchParams.get('session')")
    fresh = context.new_page()
    fresh.goto(f"{live_server.url}/?session={sid}")
    fresh.wait_for_selector("body[data-ready='1']")
    print(f"page ready with a session open: {fresh.evaluate('performance.now()'):.0f} ms")
    assert fresh.locator("#graph g.bt-node").count() >= 3
    fresh.close()


def test_demonstration_linked_views(context, live_server, shot, axe_js):
    page = context.new_page()
    page.set_viewport_size(DESKTOP)
    page.goto(live_server.url)
    page.wait_for_selector("body[data-ready='1']")
    page.click("#start > summary")  # the last session is open, so Start is folded
    page.select_option("#demo-select", "cleaning")
    page.click("#demo-load")
    page.wait_for_selector("#job:not([hidden])")
    page.wait_for_selector("#demo:not([hidden]) #timeline .mark", timeout=120_000)
    marks = page.eval_on_selector_all("#timeline .mark", "ms => ms.map(m => m.textContent)")
    assert marks[:2] == ["TP1", "TP2"] and len(marks) == page.locator("#poses tbody tr").count()
    page.wait_for_function("(v => v.readyState >= 1 && v.duration > 10)(document.getElementById('video'))")
    page.wait_for_function("document.getElementById('mi-plot').naturalWidth > 100")
    t_s = float(page.get_attribute("#timeline .mark >> nth=2", "data-t"))
    page.click("#poses tr[data-index='3'] button.tp")
    page.wait_for_function(f"Math.abs(document.getElementById('video').currentTime - {t_s}) < 0.5")
    assert page.get_attribute("#timeline .mark >> nth=2", "class") == "mark current"
    assert page.locator("#graph g.bt-node.highlight g.port.highlight[data-port='target-pose_3']").count() == 1
    # ... and marks it on the MI plot: the marker stands on the dot matplotlib drew for TP3,
    # found in the PNG's pixels (tests/mi_dots.py), within 3 px of the image as shown
    page.wait_for_selector("#mi-cursor:not([hidden])")
    assert page.get_attribute("#mi-cursor", "data-label") == "TP3"
    png = page.request.get(page.evaluate("document.getElementById('mi-plot').src")).body()
    dots = dot_centres(png)
    assert len(dots) == page.locator("#timeline .mark").count()
    box = page.evaluate("""() => {
      const img = document.getElementById('mi-plot').getBoundingClientRect();
      const c = document.getElementById('mi-cursor').getBoundingClientRect();
      return {x: c.left + c.width / 2 - img.left, top: c.top - img.top, bottom: c.bottom - img.top,
              width: img.width, height: img.height,
              natural: document.getElementById('mi-plot').naturalWidth};
    }""")
    scale = box["width"] / box["natural"]
    dot_x, dot_y = dots[2]
    assert abs(box["x"] - dot_x * scale) <= 3, (box, dots[2], scale)
    assert box["top"] < dot_y * scale < box["bottom"], "the marker spans the panel the dot is in"
    page.click("#poses tr[data-index='5'] button.tp")
    page.wait_for_selector("#mi-cursor[data-label='TP5']")
    x5 = page.evaluate("""() => document.getElementById('mi-cursor').getBoundingClientRect().left + 1
      - document.getElementById('mi-plot').getBoundingClientRect().left""")
    assert abs(x5 - dots[4][0] * scale) <= 3
    page.click("#poses tr[data-index='3'] button.tp")
    assert_accessible(page, axe_js, "demonstration with a TP marked")
    page.click("#zoom-in")
    w1 = float(page.get_attribute("#graph", "width"))
    page.click("#zoom-fit")
    w2 = float(page.get_attribute("#graph", "width"))
    assert w1 != w2 and w2 <= page.evaluate("document.getElementById('graph-wrap').clientWidth")
    shot(page, "demonstration")
    page.fill("#request", REQUEST)
    page.keyboard.press("Enter")
    page.wait_for_selector("#version-title:has-text('version 1')")
    page.click("#verify-btn")
    page.wait_for_selector("#verdict.pass, #verdict.fail", timeout=90_000)
    page.evaluate("document.getElementById('video').currentTime = 9")
    page.wait_for_function("document.getElementById('video').readyState >= 2")
    page.evaluate("window.scrollTo(0, 0)")
    docs_shot(page, "ui.png")
    docs_shot(page, "ui-desktop-full.png", full_page=True)
    page.set_viewport_size(PHONE)
    assert no_overflow(page) <= 390
    page.evaluate("window.scrollTo(0, 0)")
    docs_shot(page, "ui-phone.png")
    page.locator("#conversation").scroll_into_view_if_needed()
    docs_shot(page, "ui-phone-conversation.png")
    page.close()
