"""softgl: OpenGL 1.x (GL, GLU, GLUT) as a software renderer, with PyOpenGL's API.

`softgl` also stands in for PyOpenGL's top-level `OpenGL` package (see softgl.compat),
so the switches PyOpenGL programs set there live here too.
"""
__version__ = "0.1.0"

from softgl import _heap as _heap
from softgl import _jit_cache as _jit_cache

_jit_cache.install()          # before any kernel module is imported
_heap.install()               # large per-frame arrays stay in the heap (see _heap.py)

# PyOpenGL's global switches (OpenGL.ERROR_CHECKING etc.).  ERROR_CHECKING makes every
# GL call that records an error raise softgl.error.GLError, as PyOpenGL does by default.
ERROR_CHECKING = True
ERROR_LOGGING = False
ERROR_ON_COPY = False
ARRAY_SIZE_CHECKING = True
STORE_POINTERS = True
CONTEXT_CHECKING = False
FULL_LOGGING = False
ALLOW_NUMPY_SCALARS = True
USE_ACCELERATE = False
FORWARD_COMPATIBLE_ONLY = False


def offscreen(width, height, double=True, alpha=True, depth=True, stencil=True, accum=False,
              stereo=False):
    """Create a GL context of the given size with no window, make it current, return it.

    The headless counterpart of eglCreatePbufferSurface + eglMakeCurrent: every softgl.GL
    call then draws into this context's framebuffer."""
    from softgl.engine import context
    ctx = context.Context(width, height, double=double, stereo=stereo, alpha=alpha,
                          depth=depth, stencil=stencil, accum=accum)
    context.make_current(ctx)
    return ctx


def set_phong_shading(enabled=True, reflection="blinn"):
    """softgl extension: light every fragment (Phong shading, interpolated normals) instead
    of every vertex, for the current context; reflection "blinn" (GL's (n.h)^s) or
    "phong" (Phong's (R.V)^s).  The same as glEnable(softgl.GL.SOFTGL_PHONG_SHADING)."""
    from softgl.engine import phong
    phong.set_phong_shading(enabled, reflection)


def set_bump_map(source, scale=0.05, unit=0, wrap="repeat"):
    """softgl extension: bump mapping (§6.4) for the current context.  source: a 2-D array
    of heights (row 0 at t = 0) or the name of a GL_TEXTURE_2D texture (its luminance is
    the height); None switches bump mapping off.  The height field, addressed by texture
    unit `unit`'s coordinates, perturbs the normals of lit smooth-shaded primitives, which
    are then lit per fragment; scale is the eye-space height of the value 1; wrap
    "repeat" or "clamp" (arrays; a texture's own wrap modes apply).  See engine/bump.py."""
    from softgl.engine import bump
    bump.set_bump_map(source, scale, unit, wrap)


from softgl import textures  # noqa: E402,F401  (procedural 3D textures, load_texture)
