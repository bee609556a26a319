"""Two `replan ui` processes serving ONE session folder (issue 15, "two processes return 404
'session moved on'"): each app below has its own context, locks and jobs, as a second process
would, and both use the same SQLite store. A write made by one is seen by the other at its next
request; a write based on an old version is the stale-tab 409, never a 404."""

import threading
import time

from test_web_api import make_app, new_example
from web_client import page_client


def head(client, sid):
    r = client.get(f"/api/sessions/{sid}")
    assert r.status_code == 200, r.text
    return r.json()


def edit(client, sid, index, vertical, base):
    row = {"path": "1", "index": index, "ip": "bottom-left corner", "vertical": vertical, "axis": "tilting",
           "angle_deg": 10, "duration_s": 2.0, "base_version": base}
    return client.post(f"/api/sessions/{sid}/poses", json=row)


def test_two_apps_on_one_folder_write_alternately(tmp_path):
    with page_client(make_app(tmp_path)) as a, page_client(make_app(tmp_path)) as b:
        sid = new_example(a)
        assert head(b, sid)["head"] == 0, "a session made by one process is listed by the other"
        assert sid in [s["id"] for s in b.get("/api/sessions").json()]
        verticals = ["touching", "above", "touching", "above", "touching", "above"]
        for k, vertical in enumerate(verticals):
            writer, reader = (a, b) if k % 2 == 0 else (b, a)
            seen = head(writer, sid)["head"]
            assert seen == k, f"write {k}: the writer sees version {seen}, the store holds {k}"
            r = edit(writer, sid, 2, vertical, seen)
            assert r.status_code == 200 and r.json()["version"] == k + 1, r.text
            state = head(reader, sid)
            assert state["head"] == k + 1
            assert state["current"]["poses"][0]["waypoints"][1]["vertical"] == vertical
        # undo, restore and rating alternate too
        assert a.post(f"/api/sessions/{sid}/undo", json={"base_version": 6}).json() == {"version": 7}
        assert b.post(f"/api/sessions/{sid}/versions/6/restore", json={"base_version": 7}).json() == {"version": 8}
        assert [v["kind"] for v in head(a, sid)["versions"]][-2:] == ["undo", "restore"]

        # a real conflict: b writes on the version a has already moved on from
        assert edit(a, sid, 3, "touching", 8).status_code == 200
        for stale in (edit(b, sid, 3, "above", 8),
                      b.post(f"/api/sessions/{sid}/undo", json={"base_version": 8}),
                      b.post(f"/api/sessions/{sid}/versions/0/restore", json={"base_version": 8}),
                      b.post(f"/api/sessions/{sid}/refine", json={"request": "touch", "base_version": 8}),
                      b.post(f"/api/sessions/{sid}/versions/8/rating", json={"rating": "partly"})):
            assert stale.status_code == 409, stale.text
            assert "changed in another tab" in stale.json()["detail"] and "reload" in stale.json()["detail"]
        assert head(b, sid)["head"] == 9, "no stale write was stored"


def test_simultaneous_writes_from_two_apps_store_exactly_one(tmp_path, monkeypatch):
    """Both apps undo/restore on the same version at the same moment: the check of the version and
    the write are one step across processes, so one write is stored and every other is a 409.
    (The check is slowed down so that, without a lock across the apps, every write would pass it.)"""
    from replan.web import refining

    check = refining._check_base

    def slow_check(store, session_id, base):
        check(store, session_id, base)
        time.sleep(0.05)

    monkeypatch.setattr(refining, "_check_base", slow_check)
    with page_client(make_app(tmp_path)) as a, page_client(make_app(tmp_path)) as b:
        sid = new_example(a)
        assert edit(a, sid, 2, "touching", 0).status_code == 200
        for round_ in range(6):
            base = head(a, sid)["head"]
            start = threading.Barrier(8)
            codes: list[int] = []

            def write(client, k, start=start, base=base, codes=codes):
                start.wait()
                if k % 2:
                    r = client.post(f"/api/sessions/{sid}/undo", json={"base_version": base})
                else:
                    r = client.post(f"/api/sessions/{sid}/versions/{base}/restore", json={"base_version": base})
                codes.append(r.status_code)

            threads = [threading.Thread(target=write, args=(a if k < 4 else b, k)) for k in range(8)]
            for t in threads:
                t.start()
            for t in threads:
                t.join(30)
            assert sorted(codes) == [200] + [409] * 7, f"round {round_}: {codes}"
            assert head(b, sid)["head"] == base + 1
