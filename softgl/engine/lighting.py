"""Lighting (§2.14): the GL 1.x lighting equation per vertex.

Placeholder until the lighting stage lands (issue 3): lit vertices take the current
colour, clamped, as when lighting is off.
"""
from dataclasses import dataclass

import numpy as np


@dataclass
class LitColors:
    front: np.ndarray
    back: np.ndarray = None
    front_secondary: np.ndarray = None
    back_secondary: np.ndarray = None


def shade_vertices(ctx, batch, eye, modelview):
    n = batch.count
    col = np.clip(np.broadcast_to(batch.color, (n, 4)), 0.0, 1.0).astype(np.float32)
    return LitColors(col, None, np.zeros((n, 4), np.float32), None)
