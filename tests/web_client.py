"""How the web tests talk to the app: as the page does (its site's origin and the settings token
it reads from /api/info), and by polling a background job as the page does."""

from __future__ import annotations

import time
from typing import Any

from fastapi.testclient import TestClient


def page_client(app: Any, client_host: str = "127.0.0.1", site: str = "127.0.0.1") -> TestClient:
    """A TestClient that talks like the page served at ``site`` to a browser at ``client_host``
    (by default both this machine's loopback address)."""
    client = TestClient(app, base_url=f"http://{site}", client=(client_host, 50000),
                        headers={"origin": f"http://{site}"})
    client.headers["x-replan-token"] = client.get("/api/info").json()["token"]
    return client


def wait_job(client: TestClient, job: dict[str, Any], timeout_s: float = 120.0) -> dict[str, Any]:
    """The job's state once it is done or failed (fails the test after ``timeout_s``)."""
    deadline = time.monotonic() + timeout_s
    while job["state"] not in ("done", "failed"):
        assert time.monotonic() < deadline, job
        time.sleep(0.05)  # polling a background thread, as the page does
        job = client.get(f"/api/jobs/{job['id']}").json()
    return job
