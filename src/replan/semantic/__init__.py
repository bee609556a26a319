"""The semantic layer: Plan Explainer, Plan Synthesizer and label repair (DESIGN.md 5-7)."""

from .decoder import DecoderParams, align, decode, decode_pose
from .encoder import EncoderParams, encode, encode_pose, snap_angle

__all__ = [
    "DecoderParams", "EncoderParams", "align", "decode", "decode_pose", "encode", "encode_pose",
    "snap_angle",
]
