"""Planning: key poses -> exeBT_0, and the one-call video -> exeBT_0 extraction."""

from .extract import ExtractionResult, ProgressCallback, extract
from .plan import plan_from_keyposes

__all__ = ["ExtractionResult", "ProgressCallback", "extract", "plan_from_keyposes"]
