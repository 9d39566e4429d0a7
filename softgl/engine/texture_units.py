"""The texture images and parameters of the enabled units, packed for the kernels.

Placeholder until texturing lands (issue 5): no unit is sampled yet.
"""
from softgl.engine import fragment as FR
from softgl.engine import fragment_state as F

_EMPTY = None


def kernel_arguments(ctx, layout, fsi):
    """(tex_images, tex_desc, tex_params) for a draw; clears units it cannot sample."""
    global _EMPTY
    if _EMPTY is None:
        _EMPTY = FR.empty_texture_arguments()
    fsi[F.TEXTURE_UNITS_ON] = 0
    return _EMPTY
