"""The rasterizer's fused fast paths (flat colour, smooth colour with only the depth test)
must give exactly the pixels of the general fragment path.  The general path is forced by
state that changes no fragment: an alpha test with GL_ALWAYS."""
import numpy as np
import pytest

from conftest import read_rgb


def _projection(gl, perspective):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    if perspective:
        gl.glFrustum(-1, 1, -1, 1, 1, 10)
    else:
        gl.glOrtho(-1, 1, -1, 1, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _scene(gl, rng, mode, perspective, depth_func):
    gl.glClearColor(0.1, 0.2, 0.3, 1.0)
    gl.glClearDepth(0.0 if depth_func == gl.GL_GREATER else 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    _projection(gl, perspective)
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


def _smooth_lines(gl, rng, perspective, depth, blend, flat, width):
    gl.glClearColor(0.3, 0.1, 0.2, 0.6)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    _projection(gl, perspective)
    (gl.glEnable if depth else gl.glDisable)(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    (gl.glEnable if blend else gl.glDisable)(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glShadeModel(gl.GL_FLAT if flat else gl.GL_SMOOTH)
    gl.glEnable(gl.GL_LINE_SMOOTH)
    gl.glLineWidth(width)
    n = 120
    pos = np.c_[rng.uniform(-2, 2, (n * 2, 2)), rng.uniform(-9, -1.5, (n * 2, 1))]
    col = rng.uniform(0, 1, (n * 2, 4))
    gl.glBegin(gl.GL_LINES)
    for p, c in zip(pos, col):
        gl.glColor4f(*c)
        gl.glVertex3f(*p)
    gl.glEnd()
    data = gl.glReadPixels(0, 0, 64, 64, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(64, 64, 4).copy()


@pytest.mark.parametrize("perspective", [False, True])
@pytest.mark.parametrize("depth", [False, True])
@pytest.mark.parametrize("blend", [False, True])
@pytest.mark.parametrize("flat,width", [(False, 1.0), (False, 3.5), (True, 2.0)])
def test_smooth_line_fused_path_equals_general_path(gl, perspective, depth, blend, flat,
                                                    width):
    """Smooth lines with only coverage, a GL_LESS depth test and the over-blend or a plain
    write take antialias.fused_line_span; the general fragment path (forced by an alpha
    test that passes everything) must give the same bytes, alpha included."""
    args = (perspective, depth, blend, flat, width)
    fast = _smooth_lines(gl, np.random.default_rng(11), *args)
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_ALWAYS, 0.0)
    general = _smooth_lines(gl, np.random.default_rng(11), *args)
    gl.glDisable(gl.GL_ALPHA_TEST)
    assert len(np.unique(fast.reshape(-1, 4), axis=0)) > 100      # many colours drawn
    assert np.array_equal(fast, general)
