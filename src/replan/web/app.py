"""The FastAPI app factory: static page, local vendor files, the JSON API, and the safety layer.

Safety (issue 6, item 8): the server binds 127.0.0.1 unless told otherwise (``replan ui``);
requests whose ``Host`` is not the server's own name are refused (DNS rebinding), so are
cross-site writes (an ``Origin`` other than the page's own, ``null`` included); bodies larger
than the upload limit are refused from their ``Content-Length`` before they are read; a content
security policy keeps the page from loading anything that is not served here.
"""

from __future__ import annotations

import ipaddress
from collections.abc import AsyncIterator, Awaitable, Callable
from contextlib import asynccontextmanager
from importlib import resources
from pathlib import Path
from urllib.parse import urlsplit

from fastapi import FastAPI, Request, Response
from fastapi.responses import FileResponse, JSONResponse
from fastapi.staticfiles import StaticFiles

from replan.errors import ReplanError
from replan.refine.backend import BackendRegistry
from replan.refine.session import SessionError

from .config import LOOPBACK_HOSTS, WebConfig
from .context import AppContext
from .errors import NotFoundError, WebError
from .voice import Transcriber

STATIC = Path(str(resources.files("replan.web").joinpath("static")))
CSP = ("default-src 'self'; script-src 'self' 'unsafe-eval'; style-src 'self' 'unsafe-inline'; "
       "img-src 'self' data: blob:; media-src 'self' blob:; connect-src 'self'; worker-src 'self' blob:; "
       "object-src 'none'; base-uri 'none'; frame-ancestors 'none'")


def is_loopback(host: str) -> bool:
    """Whether ``host`` (a name or an address) is this machine only."""
    if host in LOOPBACK_HOSTS:
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def plotly_js() -> Path | None:
    """``plotly.min.js`` from the installed ``plotly`` Python package (never a CDN)."""
    try:
        import plotly
    except ImportError:
        return None
    path = Path(plotly.__file__).parent / "package_data" / "plotly.min.js"
    return path if path.is_file() else None


def _host_of(value: str) -> str:
    return (urlsplit(f"//{value}").hostname or "").lower()


def create_app(config: WebConfig | None = None, *, registry: BackendRegistry | None = None,
               transcriber: Transcriber | None = None, allowed_hosts: tuple[str, ...] = ()) -> FastAPI:
    """The app. ``registry`` replaces the default backends (plugins, tests); ``allowed_hosts``
    adds host names the page may be reached by (``replan ui --host`` adds its own; ``*`` any)."""
    ctx = AppContext(config or WebConfig(), registry=registry, transcriber=transcriber)

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        yield
        ctx.jobs.shutdown()

    app = FastAPI(title="replan", docs_url=None, redoc_url=None, openapi_url=None, lifespan=lifespan)
    app.state.ctx = ctx
    hosts = {h.lower() for h in (*LOOPBACK_HOSTS, *allowed_hosts)}
    video_limit = ctx.config.max_video_bytes + 1_000_000
    other_limit = max(ctx.config.max_plan_bytes, ctx.config.voice.max_audio_bytes) + 1_000_000

    @app.middleware("http")
    async def guard(request: Request, call_next: Callable[[Request], Awaitable[Response]]) -> Response:
        netloc = request.headers.get("host", "").lower()
        host = _host_of(netloc)
        if host not in hosts and "*" not in hosts:
            return JSONResponse({"detail": f"host '{host}' is not served here"}, status_code=421)
        origin = request.headers.get("origin")
        writes = request.method not in ("GET", "HEAD", "OPTIONS")
        if writes and origin is not None and urlsplit(origin).netloc.lower() != netloc:
            return JSONResponse({"detail": "cross-site request refused"}, status_code=403)
        length = request.headers.get("content-length")
        body_limit = video_limit if request.url.path == "/api/sessions/video" else other_limit
        if length is not None and (not length.isdigit() or int(length) > body_limit):
            return JSONResponse({"detail": f"request body above the limit of {body_limit} bytes"},
                                status_code=413)
        response = await call_next(request)
        response.headers["Content-Security-Policy"] = CSP
        response.headers["X-Content-Type-Options"] = "nosniff"
        response.headers["Referrer-Policy"] = "no-referrer"
        return response

    @app.exception_handler(WebError)
    async def web_error(request: Request, exc: WebError) -> JSONResponse:
        return JSONResponse({"detail": str(exc)}, status_code=exc.status)

    @app.exception_handler(SessionError)
    async def session_error(request: Request, exc: SessionError) -> JSONResponse:
        return JSONResponse({"detail": str(exc)}, status_code=404)

    @app.exception_handler(ReplanError)
    async def replan_error(request: Request, exc: ReplanError) -> JSONResponse:
        return JSONResponse({"detail": str(exc)}, status_code=400)

    @app.get("/", include_in_schema=False)
    def index() -> FileResponse:
        return FileResponse(STATIC / "index.html", headers={"Cache-Control": "no-store"})

    @app.get("/vendor/plotly.min.js", include_in_schema=False)
    def vendor_plotly() -> FileResponse:
        path = plotly_js()
        if path is None:
            raise NotFoundError("plotly is not installed; the 3D view is off (pip install plotly)")
        return FileResponse(path, media_type="text/javascript", headers={"Cache-Control": "max-age=86400"})

    app.mount("/static", StaticFiles(directory=STATIC), name="static")

    from .routes import router

    app.include_router(router)
    return app
