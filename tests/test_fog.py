"""Fog (§3.10) against the formulas: the three fog factor curves, the fog coordinate from
glFogCoord (GL_FOG_COORD_SRC) or from the eye distance |z_eye| interpolated per fragment,
fog hints, and what fog leaves alone.

    LINEAR f = (end - c) / (end - start)   EXP f = exp(-density c)   EXP2 f = exp(-(density c)^2)
    C = f C_fragment + (1 - f) C_fog for R, G, B; f clamped to [0, 1]
"""
import math

import numpy as np
import pytest

from conftest import pixel_ortho

N = 64
FRAG = np.array([1.0, 0.5, 0.0])
FOG = np.array([0.0, 0.25, 1.0])


def fog_factor(mode, c, density=1.0, start=0.0, end=1.0):
    c = abs(c)
    if mode == "LINEAR":
        f = c - end if end == start else (end - c) / (end - start)
    elif mode == "EXP":
        f = math.exp(-density * c)
    else:
        f = math.exp(-(density * c) ** 2)
    return min(1.0, max(0.0, f))


def expected(f):
    return np.floor((f * FRAG + (1 - f) * FOG) * 255 + 0.5)


def read(gl):
    data = gl.glReadPixels(0, 0, N, N, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(N, N, 4).astype(int)


def setup(gl, mode, density=1.0, start=0.0, end=1.0):
    pixel_ortho(gl)
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, getattr(gl, "GL_" + mode))
    gl.glFogf(gl.GL_FOG_DENSITY, density)
    gl.glFogf(gl.GL_FOG_START, start)
    gl.glFogf(gl.GL_FOG_END, end)
    gl.glFogfv(gl.GL_FOG_COLOR, list(FOG) + [0.5])
    gl.glColor4f(*FRAG, 0.75)


CURVES = [("LINEAR", 1.0, 2.0, 10.0), ("LINEAR", 1.0, 10.0, 2.0), ("LINEAR", 1.0, 3.0, 3.0),
          ("EXP", 0.35, 0.0, 1.0), ("EXP", 2.0, 0.0, 1.0), ("EXP2", 0.2, 0.0, 1.0),
          ("EXP2", 1.3, 0.0, 1.0)]


@pytest.mark.parametrize("mode,density,start,end", CURVES)
def test_fog_factor_curves_with_fog_coordinates(gl, mode, density, start, end):
    """One quad per fog coordinate c in -2..14: the colour follows the curve f(c)."""
    setup(gl, mode, density, start, end)
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)
    coords = np.linspace(-2.0, 14.0, 32)
    for i, c in enumerate(coords):
        gl.glBegin(gl.GL_QUADS)
        gl.glFogCoordf(c)
        for x, y in ((2 * i, 0), (2 * i + 2, 0), (2 * i + 2, 4), (2 * i, 4)):
            gl.glVertex2f(x, y)
        gl.glEnd()
    img = read(gl)
    for i, c in enumerate(coords):
        want = expected(fog_factor(mode, c, density, start, end))
        got = img[1, 2 * i]
        assert np.abs(got[:3] - want).max() <= 1, (c, got, want)
        assert got[3] == 191                    # alpha is not fogged


def test_current_fog_coordinate_and_fog_coordinate_arrays(gl):
    setup(gl, "LINEAR", 1.0, 0.0, 8.0)
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)
    gl.glFogCoordf(2.0)                          # current value, set outside glBegin
    gl.glRectf(0, 0, 8, 8)
    coords = np.array([6.0, 6.0, 6.0, 6.0], np.float32)
    verts = np.array([[8, 0], [16, 0], [16, 8], [8, 8]], np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_FOG_COORD_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, verts)
    gl.glFogCoordPointer(gl.GL_FLOAT, 0, coords)
    gl.glDrawArrays(gl.GL_QUADS, 0, 4)
    gl.glDisableClientState(gl.GL_FOG_COORD_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    img = read(gl)
    assert np.abs(img[4, 4, :3] - expected(0.75)).max() <= 1
    assert np.abs(img[4, 12, :3] - expected(0.25)).max() <= 1


@pytest.mark.parametrize("mode", ["LINEAR", "EXP", "EXP2"])
def test_eye_distance_fog_per_fragment(gl, mode):
    """A quad sloping from z_eye -1 to -21 across the window: per-fragment fog follows
    f(|z_eye|) at every pixel centre, for every glHint, not a per-vertex interpolation."""
    density, start, end = 0.15, 1.0, 21.0
    images = []
    for hint in ("FASTEST", "NICEST", "DONT_CARE"):
        setup(gl, mode, density, start, end)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0, N, 0, N, 0, 30)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glHint(gl.GL_FOG_HINT, getattr(gl, "GL_" + hint))
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((0, 0), (N, 0), (N, N), (0, N)):
            gl.glVertex3f(x, y, -1.0 - 20.0 * x / N)
        gl.glEnd()
        images.append(read(gl))
    assert all((im == images[0]).all() for im in images)
    img = images[0]
    for x in range(0, N, 3):
        c = 1.0 + 20.0 * (x + 0.5) / N
        want = expected(fog_factor(mode, c, density, start, end))
        assert np.abs(img[20, x, :3] - want).max() <= 1, (x, img[20, x], want)


def test_fog_on_lines_points_and_bitmaps(gl):
    setup(gl, "EXP", 0.5, 0.0, 1.0)
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)
    gl.glFogCoordf(1.0)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(0, 10.5)
    gl.glVertex2f(N, 10.5)
    gl.glEnd()
    gl.glPointSize(3)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(20.5, 30.5)
    gl.glEnd()
    gl.glFogCoordf(3.0)
    gl.glRasterPos2f(40, 40)
    assert gl.glGetFloatv(gl.GL_CURRENT_RASTER_DISTANCE) == 3.0   # the fog coordinate
    gl.glBitmap(8, 1, 0, 0, 0, 0, np.full(1, 0xFF, np.uint8))
    img = read(gl)
    want = expected(math.exp(-0.5))
    assert np.abs(img[10, 30, :3] - want).max() <= 1
    assert np.abs(img[30, 20, :3] - want).max() <= 1
    # pixel rectangles are fogged with fog coordinate 0, as on Mesa: f(0) = 1 for EXP ...
    assert np.abs(img[40, 42, :3] - expected(1.0)).max() <= 1
    setup(gl, "LINEAR", 1.0, -5.0, 5.0)       # ... and 0.5 for this linear fog
    gl.glRasterPos2f(40, 40)
    gl.glDrawPixels(2, 1, gl.GL_RGBA, gl.GL_FLOAT, np.array([[*FRAG, 1]] * 2, np.float32))
    assert np.abs(read(gl)[40, 40, :3] - expected(0.5)).max() <= 1


def test_fog_disabled_and_state(gl):
    pixel_ortho(gl)
    gl.glColor3f(*FRAG)
    gl.glFogfv(gl.GL_FOG_COLOR, [0, 0, 1, 1])
    gl.glRectf(0, 0, 8, 8)
    assert list(read(gl)[1, 1, :3]) == [255, 128, 0]
    assert gl.glGetIntegerv(gl.GL_FOG_MODE) == gl.GL_EXP          # defaults (Table 6.12)
    assert gl.glGetFloatv(gl.GL_FOG_DENSITY) == 1.0
    assert gl.glGetIntegerv(gl.GL_FOG_COORD_SRC) == gl.GL_FRAGMENT_DEPTH
    assert gl.glGetIntegerv(gl.GL_FOG_HINT) == gl.GL_DONT_CARE
    gl.glFogf(gl.GL_FOG_DENSITY, -1.0)
    assert gl.glGetError() == gl.GL_INVALID_VALUE
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINE)
    assert gl.glGetError() == gl.GL_INVALID_ENUM
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_LINEAR)
    assert gl.glGetError() == gl.GL_INVALID_ENUM
    assert gl.glGetIntegerv(gl.GL_FOG_MODE) == gl.GL_EXP
    gl.glFogfv(gl.GL_FOG_COLOR, [0.25, 0.5, 0.75, 1.0])
    assert np.allclose(gl.glGetFloatv(gl.GL_FOG_COLOR), [0.25, 0.5, 0.75, 1.0])


def test_nan_fog_coordinate_does_not_crash(gl):
    setup(gl, "EXP2", 1.0)
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)
    gl.glFogCoordf(float("nan"))
    gl.glRectf(0, 0, 4, 4)
    gl.glFogCoordf(float("inf"))
    gl.glRectf(4, 0, 8, 4)
    img = read(gl)
    assert np.abs(img[1, 5, :3] - expected(0.0)).max() <= 1
