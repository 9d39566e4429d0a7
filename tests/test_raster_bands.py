"""The rasterizer's split of the rows between threads (raster/triangles.py): bands of rows
dealt out to parts, each part drawing every primitive's rows in its own bands in submission
order.  The image must not depend on the number of parts or on the band height, bit for
bit, for primitives that are blended over each other and cross the bands; and vertices
are snapped once, to 1/256 pixel, the unusable ones (NaN, infinite, far outside any
viewport) marked so that their primitives are not drawn."""
import numba
import numpy as np
import pytest

from softgl.engine.raster import triangles as RT


def test_snap_vertices():
    win = np.array([[0.0, 0.0, 0, 1], [1.5, -2.25, 0, 1], [0.001953125, 3.998, 0, 1],
                    [-0.001953125, 1e-9, 0, 1], [np.nan, 1.0, 0, 1], [1.0, np.inf, 0, 1],
                    [5e6, 1.0, 0, 1], [1.0, -5e6, 0, 1], [4e6, -4e6, 0, 1]])
    expected = [[0, 0], [384, -576], [1, 1023], [0, 0]] + [[RT.INVALID] * 2] * 4 \
        + [[1024000000, -1024000000]]
    for n in (1, RT.PARALLEL_ITEMS):                  # the serial and the parallel pass
        big = np.repeat(win, n, axis=0)
        xy = RT.snap_vertices(big)
        assert xy.dtype == np.int32
        assert xy[::n].tolist() == expected


def _draw_triangles(gl, tris, colors, scissor):
    gl.glClearColor(0.2, 0.1, 0.3, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glShadeModel(gl.GL_SMOOTH)
    if scissor:
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(5, 9, 50, 40)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(2, gl.GL_DOUBLE, 0, tris)
    gl.glColorPointer(4, gl.GL_DOUBLE, 0, colors)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, len(tris))
    gl.glDisable(gl.GL_SCISSOR_TEST)
    data = gl.glReadPixels(0, 0, 64, 64, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(64, 64, 4).copy()


@pytest.mark.parametrize("band_height", [1, 7, 16, 32])
@pytest.mark.parametrize("scissor", [False, True])
def test_triangles_on_bands_draw_as_one_band(gl, monkeypatch, band_height, scissor):
    """Small and large triangles, blended, crossing the bands' borders, some with a NaN
    vertex: 2 parts on bands of any height give the pixels of one part, bit for bit."""
    rng = np.random.default_rng(7)
    n = 3000
    first = rng.uniform(-1.1, 1.1, (n, 1, 2))
    size = np.where(rng.random((n, 1, 1)) < 0.9, 0.05, 0.6)      # mostly small ones
    tris = (first + rng.uniform(-1, 1, (n, 3, 2)) * size).reshape(-1, 2)
    tris[5::97] = np.nan
    colors = rng.uniform(0, 1, (3 * n, 4))
    threads = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        one_band = _draw_triangles(gl, tris, colors, scissor)
        numba.set_num_threads(2)
        monkeypatch.setattr(RT, "BAND_HEIGHT", band_height)
        bands = _draw_triangles(gl, tris, colors, scissor)
    finally:
        numba.set_num_threads(threads)
    assert len(np.unique(one_band.reshape(-1, 4), axis=0)) > 500     # many drawn
    assert np.array_equal(bands, one_band)


@pytest.mark.parametrize("width,flat", [(1.0, False), (3.0, True), (2.5, False)])
def test_lines_on_bands_draw_as_one_band(gl, monkeypatch, width, flat):
    """Aliased lines, blended and crossing each other and the bands' borders: on several
    bands they must give the pixels of one band (one thread) bit for bit."""

    rng = np.random.default_rng(11)
    n = 400
    pos = rng.uniform(-1.1, 1.1, (2 * n, 2))
    pos[::7] = np.nan                             # segments that are not drawn
    col = rng.uniform(0, 1, (2 * n, 4))

    def draw():
        gl.glClearColor(0.2, 0.1, 0.3, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glShadeModel(gl.GL_FLAT if flat else gl.GL_SMOOTH)
        gl.glLineWidth(width)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(2, gl.GL_DOUBLE, 0, pos)
        gl.glColorPointer(4, gl.GL_DOUBLE, 0, col)
        gl.glDrawArrays(gl.GL_LINES, 0, 2 * n)
        data = gl.glReadPixels(0, 0, 64, 64, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
        return np.frombuffer(data, np.uint8).reshape(64, 64, 4).copy()

    threads = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        one_band = draw()
        numba.set_num_threads(2)
        monkeypatch.setattr(RT, "BAND_HEIGHT", 16)
        bands = draw()
    finally:
        numba.set_num_threads(threads)
    assert len(np.unique(one_band.reshape(-1, 4), axis=0)) > 200     # many lines drawn
    assert np.array_equal(bands, one_band)
