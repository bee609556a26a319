"""The whole page in Chromium: load the cleaning example, refine it by typing (interpreter backend),
see the changed poses highlighted, rate, undo, edit a pose in the table, verify in the twin,
export, copy to the clipboard, reload and find the session intact."""

import pytest

from replan import bt
from replan.examples import example

REQUEST = "From step 2 to step 5 the sponge should be touching the tray"


@pytest.fixture(scope="module")
def context(launch):
    return launch()


def verticals(page):
    return page.eval_on_selector_all("#poses select.vertical", "els => els.map(e => e.value)")


def test_refine_undo_verify_export_reload(context, live_server, shot, tmp_path):
    context.grant_permissions(["clipboard-read", "clipboard-write"], origin=live_server.url)
    page = context.new_page()
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(live_server.url)
    page.wait_for_selector("body[data-ready='1']")
    shot(page, "start")
    page.click("#settings-btn")
    page.wait_for_selector("#settings[open]")
    backends = page.eval_on_selector_all("#set-backend option", "os => os.map(o => o.value)")
    assert backends[:2] == ["interpreter", "openai"]
    shot(page, "settings", full_page=False)
    page.click("#settings button[value='cancel']")
    page.wait_for_selector("#settings[open]", state="detached")

    page.select_option("#example-select", "cleaning-vision")
    page.click("#example-load")
    page.wait_for_selector("#graph g.bt-node[data-tag='ExecTrajectory']")
    assert page.locator("#graph g.bt-node").count() == 4
    assert verticals(page) == ["above", "above", "below", "above", "below"]
    assert page.locator("#poses tr.changed, #poses tr.added").count() == 0
    shot(page, "example-loaded")

    page.fill("#request", REQUEST)
    page.click("#send")
    page.wait_for_selector("#version-title:has-text('version 1')")
    assert verticals(page) == ["above", "touching", "touching", "touching", "touching"]
    changed = page.eval_on_selector_all("#poses tr.changed", "rs => rs.map(r => r.dataset.index)")
    assert changed == ["2", "3", "4", "5"]
    assert page.locator("#graph rect.port-changed").count() == 5, "TP2..TP5 and the stiffness"
    assert page.locator("#changes li").count() >= 4
    shot(page, "refined")

    page.click("button.rate[data-rating='partly']")
    page.wait_for_selector("button.rate.chosen[data-rating='partly']")
    page.click("#undo")
    page.wait_for_selector("#version-title:has-text('version 2')")
    assert verticals(page) == ["above", "above", "below", "above", "below"]
    assert page.locator("#versions tbody tr").count() == 3
    shot(page, "undone")

    page.click("#versions tr[data-version='1'] button.restore")
    page.wait_for_selector("#version-title:has-text('version 3')")
    row = page.locator("#poses tr[data-index='1']")
    row.locator("select.ip").select_option("top-left corner")
    row.locator("button.apply").click()
    page.wait_for_selector("#version-title:has-text('version 4')")
    assert page.eval_on_selector_all("#poses tr.changed", "rs => rs.map(r => r.dataset.index)") == ["1"]
    shot(page, "table-edit")

    page.click("#verify-btn")
    page.wait_for_selector("#verdict.pass, #verdict.fail", timeout=60_000)
    page.wait_for_selector("#plots img")
    page.wait_for_selector("#traj3d.js-plotly-plot .main-svg")
    assert "(version 4)" in page.inner_text("#verdict")
    assert page.locator("#reasons li").count() >= 1
    verdict = page.inner_text("#verdict")
    shot(page, "verified")

    with page.expect_download() as info:
        page.click("#dl-exe")
    path = tmp_path / "plan.exe.xml"
    info.value.save_as(path)
    exe = bt.load(path)
    assert exe.is_numeric and info.value.suggested_filename == "cleaning-vision-v4.exe.xml"
    vision = example("cleaning-vision").exe.trajectories()[0][1].waypoints
    got = exe.trajectories()[0][1].waypoints
    assert got[2].target.matrix[2, 3] == pytest.approx(0.0) and got[0].target != vision[0].target
    page.click("#copy-sem")
    page.wait_for_selector("#toast.info")
    copied = page.evaluate("navigator.clipboard.readText()")
    assert bt.loads(copied).trajectories()[0][1].waypoints[0].target.ip == "top-left corner"
    shot(page, "exported")

    state = (page.inner_text("#version-title"), verticals(page), page.inner_text("#versions tbody"))
    page.reload()
    page.wait_for_selector("#graph g.bt-node[data-tag='ExecTrajectory']")
    page.wait_for_selector("#verdict.pass, #verdict.fail")
    assert (page.inner_text("#version-title"), verticals(page), page.inner_text("#versions tbody")) == state
    assert page.inner_text("#verdict") == verdict
    assert "partly" in page.inner_text("#versions tbody")
    shot(page, "reloaded")
    assert errors == []


def test_demonstration_video_with_key_instants_and_mi_plot(context, live_server, shot):
    page = context.new_page()
    page.goto(live_server.url)
    page.wait_for_selector("body[data-ready='1']")
    page.select_option("#demo-select", "cleaning")
    page.click("#demo-load")
    page.wait_for_selector("#job:not([hidden])")
    page.wait_for_selector("#demo:not([hidden]) #timeline .mark", timeout=90_000)
    marks = page.eval_on_selector_all("#timeline .mark", "ms => ms.map(m => m.textContent)")
    assert marks[:2] == ["TP1", "TP2"] and len(marks) == page.locator("#poses tbody tr").count()
    page.wait_for_function("(v => v.readyState >= 1 && v.duration > 10)(document.getElementById('video'))")
    page.wait_for_function("document.getElementById('mi-plot').naturalWidth > 100")
    page.locator("#timeline .mark").nth(2).click()
    t_s = float(page.get_attribute("#timeline .mark >> nth=2", "data-t"))
    page.wait_for_function(f"Math.abs(document.getElementById('video').currentTime - {t_s}) < 0.5")
    shot(page, "demonstration")

    page.fill("#request", REQUEST)
    page.click("#send")
    page.wait_for_selector("#version-title:has-text('version 1')")
    page.click("#verify-btn")
    page.wait_for_selector("#traj3d.js-plotly-plot .main-svg", timeout=60_000)
    page.evaluate("document.getElementById('video').currentTime = 9")
    shot(page, "overview")
