"""Texture coordinates of the vertices (§2.11.4): generation and the texture matrix.

Placeholder until texgen lands (issue 5): the current/array texture coordinates are
transformed by the unit's texture matrix.
"""
import numpy as np


def texture_coordinates(ctx, unit, batch, eye, modelview):
    n = batch.count
    tc = batch.texcoord[unit]
    tc = np.broadcast_to(tc, (n, 4)).astype(np.float64)
    m = ctx.texture_matrix[unit].top
    if not np.array_equal(m, np.identity(4)):
        tc = tc @ m.T
    return tc
