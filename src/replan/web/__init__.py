"""The local web UI: review the demonstration and the plan, refine it by typing or speaking,
see the diff, undo, verify in the twin, export for Groot2 and the robot (issue 6).

``create_app(WebConfig(...))`` returns the FastAPI app that ``replan ui`` serves on 127.0.0.1.
"""

from .app import create_app, is_loopback, plotly_js
from .config import RefineSettings, WebConfig
from .voice import Transcriber, Vocabulary, VoiceConfig

__all__ = [
    "RefineSettings", "Transcriber", "Vocabulary", "VoiceConfig", "WebConfig", "create_app", "is_loopback",
    "plotly_js",
]
