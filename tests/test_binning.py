"""Binning of primitives into bands of rows (raster/triangles.bin_rows), taken in parallel
runs: each band must list exactly the primitives whose bounding box rows overlap it, in
submission order, whatever the number of runs."""
import numpy as np
import pytest

from softgl.engine.raster import triangles as RT


def reference_bins(win, prims, band_height, nbands, xlo, ylo, xhi, yhi):
    """Per band, the primitives in order, from the bounding boxes by NumPy."""
    x = win[prims, 0]
    y = win[prims, 1]
    with np.errstate(invalid="ignore"):
        r0 = np.maximum(np.floor(y.min(1) - 0.5), ylo)
        r1 = np.minimum(np.ceil(y.max(1) - 0.5), yhi - 1)
        ok = (np.isfinite(x).all(1) & np.isfinite(y).all(1) & (r1 >= r0)
              & (x.max(1) >= xlo) & (x.min(1) <= xhi))
    bins = [[] for _ in range(nbands)]
    for t in np.nonzero(ok)[0]:
        b0 = min(int(r0[t]) // band_height, nbands - 1)
        b1 = min(int(r1[t]) // band_height, nbands - 1)
        for b in range(b0, b1 + 1):
            bins[b].append(t)
    return bins


@pytest.mark.parametrize("nchunks,nbands", [(1, 8), (2, 8), (3, 8), (7, 8), (1, 1), (2, 1)])
def test_bands_hold_their_primitives_in_order(nchunks, nbands):
    rng = np.random.default_rng(5)
    n = 40000
    win = np.zeros((n, 4))
    win[:, 0] = rng.uniform(-40, 300, n)
    win[:, 1] = rng.uniform(-40, 300, n)
    win[::997, 1] = np.nan                       # never binned
    win[::1999, 0] = np.inf
    T = 30000
    prims = rng.integers(0, n, (T, 3)).astype(np.int32)
    # mostly small triangles, as a fine mesh: the second and third vertex near the first
    small = rng.random(T) < 0.8
    win2 = np.concatenate([win, win[prims[small, 0]] + rng.uniform(-3, 3, (small.sum(), 4)),
                           win[prims[small, 0]] + rng.uniform(-3, 3, (small.sum(), 4))])
    k = small.sum()
    prims[small, 1] = n + np.arange(k)
    prims[small, 2] = n + k + np.arange(k)
    band_height = 16 if nbands > 1 else 300       # the last band takes the rows below it too
    offsets, ids = RT.bin_rows(win2, prims, band_height, nbands, 10, 5, 250, 200, nchunks)
    expected = reference_bins(win2, prims, band_height, nbands, 10, 5, 250, 200)
    assert offsets[0] == 0 and offsets.shape == (nbands + 1,)
    for b in range(nbands):
        assert ids[offsets[b]:offsets[b + 1]].tolist() == expected[b]
    if nbands > 1:
        assert sum(len(e) for e in expected) > T  # some primitives are in several bands


@pytest.mark.parametrize("width,flat", [(1.0, False), (3.0, True), (2.5, False)])
def test_lines_binned_before_setup_draw_as_one_band(gl, width, flat):
    """Aliased lines on several bands are binned as segments and set up in band order
    (pipeline._draw_segments); blended and crossing each other and the band borders,
    they must give the pixels of one band (one thread) bit for bit."""
    import numba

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
        assert RT.band_height(64) == 64
        one_band = draw()
        numba.set_num_threads(2)
        assert RT.band_height(64) < 64
        bands = draw()
    finally:
        numba.set_num_threads(threads)
    assert len(np.unique(one_band.reshape(-1, 4), axis=0)) > 200     # many lines drawn
    assert np.array_equal(bands, one_band)
