"""Texturing (§3.8): sampling of the enabled units and the texture environment.

The kernels see all texture images of a draw as one flat uint8 RGBA8 texel array
(`tex_images`), described per enabled unit by a row of `tex_desc` (int64) and
`tex_params` (float32).  The layout of those rows is this module's business; the
fragment pipeline only passes them through to `apply_units`.
"""
from numba import njit

DESC_SIZE = 64
PARAM_SIZE = 32

_JIT = dict(cache=True, error_model="numpy", nogil=True)


@njit(**_JIT)
def apply_units(n, x0, y, rgba, var, planes, mask, fsi, fsf, tex_images, tex_desc, tex_params):
    """Combine each enabled unit's texel with the fragment colours (not yet implemented:
    texturing is issue 5; the colours pass through unchanged)."""
    return
