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


@pytest.mark.parametrize("nchunks", [1, 2, 3, 7])
def test_bands_hold_their_primitives_in_order(nchunks):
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
    band_height, nbands = 16, 8                  # the last band takes the rows below it too
    offsets, ids = RT.bin_rows(win2, prims, band_height, nbands, 10, 5, 250, 200, nchunks)
    expected = reference_bins(win2, prims, band_height, nbands, 10, 5, 250, 200)
    assert offsets[0] == 0 and offsets.shape == (nbands + 1,)
    for b in range(nbands):
        assert ids[offsets[b]:offsets[b + 1]].tolist() == expected[b]
    assert sum(len(e) for e in expected) > T      # some primitives are in several bands
