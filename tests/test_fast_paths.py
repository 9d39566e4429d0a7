"""The rasterizer's fused fast paths (flat colour, smooth colour with only the depth test)
must give exactly the pixels of the general fragment path.  The general path is forced by
state that changes no fragment: an alpha test with GL_ALWAYS."""
import numpy as np
import pytest

from conftest import read_rgb


def _scene(gl, rng, mode, perspective, depth_func):
    gl.glClearColor(0.1, 0.2, 0.3, 1.0)
    gl.glClearDepth(0.0 if depth_func == gl.GL_GREATER else 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    if perspective:
        gl.glFrustum(-1, 1, -1, 1, 1, 10)
    else:
        gl.glOrtho(-1, 1, -1, 1, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(depth_func)
    gl.glShadeModel(gl.GL_SMOOTH)
    n = 60 if mode == gl.GL_TRIANGLES else 200
    pos = np.c_[rng.uniform(-3, 3, (n * 3, 2)), rng.uniform(-9, -1.5, (n * 3, 1))]
    col = rng.uniform(0, 1, (n * 3, 4))
    gl.glBegin(mode)
    for p, c in zip(pos, col):
        gl.glColor4f(*c)
        gl.glVertex3f(*p)
    gl.glEnd()
    return read_rgb(gl).copy()


@pytest.mark.parametrize("perspective", [False, True])
@pytest.mark.parametrize("prim", ["GL_TRIANGLES", "GL_LINES"])
@pytest.mark.parametrize("depth_func", ["GL_LESS", "GL_LEQUAL", "GL_GREATER"])
def test_smooth_fast_path_equals_general_path(gl, prim, perspective, depth_func):
    mode, func = getattr(gl, prim), getattr(gl, depth_func)
    fast = _scene(gl, np.random.default_rng(7), mode, perspective, func)
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_ALWAYS, 0.0)
    general = _scene(gl, np.random.default_rng(7), mode, perspective, func)
    assert len(np.unique(fast.reshape(-1, 3), axis=0)) > 100      # many colours drawn
    assert np.array_equal(fast, general)
