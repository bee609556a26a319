"""References to the previous request's steps ("make it slower" after "add a step after step 2").

The Refiner of a session keeps the steps the last applied request touched or added (a ``Focus``)
and passes it with the next request; without one, or when a singular reference meets several
touched steps, the interpreter asks. Expectations come from the start plan's own labels and
durations, never from the interpreter.
"""

from __future__ import annotations

import io
from dataclasses import replace
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from replan import bt
from replan.bt import BehaviorTree, Repeat
from replan.catalog import Catalog
from replan.cli.main import main
from replan.examples import example
from replan.refine.backend import Focus, OutcomeKind, default_registry
from replan.refine.refiner import Refiner, touched
from replan.refine.session import SessionStore
from replan.web import WebConfig, create_app

CAT = Catalog.builtin()
START = example("cleaning-user-study", CAT)


def _wps(tree: BehaviorTree):  # type: ignore[no-untyped-def]
    return tree.trajectories()[0][1].waypoints


def _refiner() -> Refiner:
    return Refiner(default_registry(plugins=False).create("interpreter"), CAT, vision_exe=START.exe)


def test_it_after_an_added_step_slows_exactly_that_step() -> None:
    r = _refiner()
    added = r.refine(START.sem, "add a step after step 2 above the center")
    assert added.success
    before = _wps(added.tree)
    assert (before[2].target.ip, before[2].target.vertical) == ("center", "above")  # the new step 3
    out = r.refine(added.tree, "make it slower")
    assert out.success, out.error
    after = _wps(out.tree)
    assert len(after) == len(before)
    assert after[2].duration_s > before[2].duration_s
    assert [w for k, w in enumerate(after) if k != 2] == [w for k, w in enumerate(before) if k != 2]
    assert [w.target for w in after] == [w.target for w in before]


def test_that_one_after_a_rotation_makes_the_rotated_step_touch() -> None:
    r = _refiner()
    start = _wps(START.sem)
    rotated = r.refine(START.sem, "rotate step 3 by 20")
    assert rotated.success
    assert _wps(rotated.tree)[2].target.angle_deg != start[2].target.angle_deg
    out = r.refine(rotated.tree, "and that one should touch too")
    assert out.success, out.error
    got = _wps(out.tree)
    assert got[2].target.vertical == "touching"
    assert got[2].target.ip == start[2].target.ip
    assert [w.target for k, w in enumerate(got) if k != 2] == [w.target for k, w in enumerate(start) if k != 2]


def test_a_singular_reference_to_two_touched_steps_asks_which() -> None:
    r = _refiner()
    slowed = r.refine(START.sem, "slow down steps 2 and 3")
    assert slowed.success
    out = r.refine(slowed.tree, "make that one faster")
    assert out.kind is OutcomeKind.QUESTION and out.tree == slowed.tree
    assert out.question is not None and "step 2 or step 3" in out.question.text
    pick = r.refine(slowed.tree, out.question.alternatives[1])  # each alternative applies without asking
    assert pick.success
    a, b = _wps(slowed.tree), _wps(pick.tree)
    assert b[2].duration_s < a[2].duration_s and b[1] == a[1]


def test_a_plural_reference_takes_all_touched_steps() -> None:
    r = _refiner()
    slowed = r.refine(START.sem, "slow down steps 2 and 3")
    out = r.refine(slowed.tree, "those steps should touch")
    assert out.success, out.error
    assert [w.target.vertical for w in _wps(out.tree)][1:3] == ["touching", "touching"]
    assert [w.target for w in _wps(out.tree)][3:] == [w.target for w in _wps(START.sem)][3:]


@pytest.mark.parametrize("request_", ["make that one faster", "the new step should touch"])
def test_without_a_previous_request_a_reference_asks(request_: str) -> None:
    out = _refiner().refine(START.sem, request_)
    assert out.kind is OutcomeKind.QUESTION and out.tree == START.sem


def test_the_focus_belongs_to_the_plan_it_was_made_on() -> None:
    r = _refiner()
    assert r.refine(START.sem, "rotate step 3 by 20").success
    out = r.refine(START.sem, "make that one slower")  # the start plan again (an undo): no focus there
    assert out.kind is OutcomeKind.QUESTION


def test_a_failed_request_keeps_the_focus() -> None:
    r = _refiner()
    added = r.refine(START.sem, "add a step after step 2 above the center")
    assert r.refine(added.tree, "put the sponge in the dishwasher").kind is OutcomeKind.REFUSED
    out = r.refine(added.tree, "make that one touch")
    assert out.success, out.error
    assert [w.target.vertical for w in _wps(out.tree)].count("touching") == 1
    assert _wps(out.tree)[2].target.vertical == "touching"


def test_touched_steps_are_numbered_in_the_new_plan() -> None:
    wps = _wps(START.sem)
    path, node = START.sem.trajectories()[0]
    new = replace(wps[1], duration_s=wps[1].duration_s + 1)
    changed = START.sem.replace_at(path, node.with_waypoints((wps[0], new, *wps[1:])))  # one added after step 1
    assert touched(START.sem, changed) == Focus(1, (2,))
    moved = START.sem.replace_at(path, node.with_waypoints((*wps[:3], replace(wps[3], duration_s=9.0), *wps[4:])))
    assert touched(START.sem, moved) == Focus(1, (4,))
    assert touched(START.sem, START.sem) is None


def test_a_repetition_touches_no_step() -> None:
    out = _refiner().refine(START.sem, "repeat the whole wiping twice")
    assert out.success
    assert any(isinstance(n, Repeat) for _, n in out.tree.walk())
    assert touched(out.previous, out.tree) is None


def test_chat_resolves_it_to_the_step_just_added(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    bt.dump(START.sem, tmp_path / "plan.sem.xml")
    bt.dump(START.exe, tmp_path / "plan.exe.xml")
    script = "add a step after step 2 above the center\nmake it slower\nsave out.xml\nquit\n"
    monkeypatch.setattr("sys.stdin", io.StringIO(script))
    code = main(["chat", "plan.sem.xml", "--vision", "plan.exe.xml", "--store", str(tmp_path / "s.db")])
    out = capsys.readouterr().out
    assert code == 0 and "read 'it' as step 3" in out
    got = _wps(bt.load(tmp_path / "out.xml"))
    start = _wps(START.sem)
    assert got[2].target.ip == "center" and got[2].duration_s > start[1].duration_s
    assert [w for k, w in enumerate(got) if k != 2] == list(start)


def test_web_page_resolves_that_one_to_the_rotated_step(tmp_path: Path) -> None:
    app = create_app(WebConfig(session_dir=tmp_path, backend="interpreter"),
                     registry=default_registry(plugins=False))
    with TestClient(app, base_url="http://127.0.0.1", client=("127.0.0.1", 50000),
                    headers={"origin": "http://127.0.0.1"}) as c:
        c.headers["x-replan-token"] = c.get("/api/info").json()["token"]
        sid = c.post("/api/sessions", json={"source": "example", "name": "cleaning-user-study"}).json()["session"]["id"]
        r = c.post(f"/api/sessions/{sid}/refine", json={"request": "rotate step 3 by 20", "base_version": 0})
        assert r.json()["kind"] == "applied", r.text
        r = c.post(f"/api/sessions/{sid}/refine", json={"request": "and that one should touch too", "base_version": 1})
        assert r.json()["kind"] == "applied", r.text
    with SessionStore(tmp_path / "sessions.db") as store:
        got = _wps(store.head(sid).sem)
    start = _wps(START.sem)
    assert got[2].target.vertical == "touching"
    assert [w.target.vertical for k, w in enumerate(got) if k != 2] == [w.target.vertical for k, w in
                                                                         enumerate(start) if k != 2]
