"""Halftoning and dithering (course §5.1.2).

A bilevel display shows more intensities than it has by spatial integration: the eye
averages a small area of on and off pixels.

* :func:`halftone_image` replaces every pixel by an n×n cell with one of n² + 1 patterns -- the
  2×2 cell gives the five levels of Fig. 5.1 -- at n times the resolution.
* :func:`ordered_dither` keeps the resolution and compares each pixel with a threshold from
  a tiled matrix: a Bayer matrix (dispersed dots) or a clustered-dot screen (dots that grow
  from the cell centre, as in print).
* :func:`floyd_steinberg` quantizes pixel by pixel and pushes each pixel's error onto its
  unvisited neighbours with weights 7/16 (right), 3/16, 5/16, 1/16 (next row).

Images are float arrays in [0, 1] of shape (H, W) or (H, W, C) (channels are dithered
independently); NaN counts as 0 and values are clipped to [0, 1].
"""
from __future__ import annotations

import numbers

import numpy as np
from numba import njit

__all__ = ["bayer_matrix", "clustered_dot_matrix", "pattern_cells", "halftone_image",
           "ordered_dither", "floyd_steinberg", "FIG_5_1_MATRIX"]

# threshold order of the 2×2 cell (Fig. 5.1): level k turns on the pixels with rank < k,
# first top left, then bottom right, so the two-pixel level is a diagonal, not a stripe
FIG_5_1_MATRIX = np.array([[0, 2], [3, 1]])
_FOLEY_3X3 = np.array([[6, 8, 4], [1, 0, 3], [5, 2, 7]])


def _size(n, name="n"):
    if isinstance(n, bool) or not isinstance(n, numbers.Integral) or not 1 <= n <= 256:
        raise ValueError(f"{name} must be an integer in 1..256, got {n!r}")
    return int(n)


def bayer_matrix(n):
    """The n×n Bayer (dispersed-dot) threshold ranks 0..n²-1, n a power of two.

    D(2n) = [[4 D(n), 4 D(n) + 2], [4 D(n) + 3, 4 D(n) + 1]], D(1) = [[0]].
    """
    n = _size(n)
    if n & (n - 1):
        raise ValueError(f"a Bayer matrix needs a power of two, got {n}")
    d = np.zeros((1, 1), np.int64)
    while d.shape[0] < n:
        d = np.block([[4 * d, 4 * d + 2], [4 * d + 3, 4 * d + 1]])
    return d


def clustered_dot_matrix(n):
    """n×n clustered-dot threshold ranks: pixels turn on in order of distance from the centre.

    Ties are broken by angle, so each level's dot is as round and compact as the grid allows.
    """
    n = _size(n)
    c = (n - 1) / 2.0
    y, x = np.mgrid[0:n, 0:n]
    dist = np.hypot(x - c, y - c)
    ang = np.arctan2(y - c, x - c)
    order = np.lexsort((ang.ravel(), np.round(dist.ravel(), 9)))
    ranks = np.empty(n * n, np.int64)
    ranks[order] = np.arange(n * n)
    return ranks.reshape(n, n)


def _matrix(matrix, n):
    if isinstance(matrix, str):
        if matrix == "bayer":
            return bayer_matrix(n)
        if matrix == "clustered":
            return clustered_dot_matrix(n)
        if matrix == "fig5.1":
            return FIG_5_1_MATRIX.copy()
        raise ValueError(f"matrix must be 'bayer', 'clustered', 'fig5.1' or an array, got {matrix!r}")
    m = np.asarray(matrix)
    if m.ndim != 2 or m.shape[0] != m.shape[1] or not np.issubdtype(m.dtype, np.integer):
        raise ValueError("a threshold matrix must be a square integer array of ranks")
    if sorted(m.ravel().tolist()) != list(range(m.size)):
        raise ValueError("a threshold matrix must hold each rank 0..n²-1 once")
    return m.astype(np.int64)


def pattern_cells(n=2, matrix=None):
    """The n² + 1 halftone patterns of an n×n cell: (n² + 1, n, n) bool, level k has k pixels on.

    Default ranks: Fig. 5.1's for n = 2, the classic 3×3 order for n = 3, Bayer otherwise.
    Row 0 of a cell is its top row.
    """
    n = _size(n)
    if matrix is None:
        matrix = FIG_5_1_MATRIX if n == 2 else _FOLEY_3X3 if n == 3 else "bayer"
    ranks = _matrix(matrix, n)
    if ranks.shape != (n, n):
        raise ValueError(f"matrix must be {n}×{n}")
    return ranks[None, :, :] < np.arange(n * n + 1)[:, None, None]


def _image(image):
    img = np.asarray(image, np.float64)
    if img.ndim not in (2, 3):
        raise ValueError("image must have shape (H, W) or (H, W, C)")
    return np.clip(np.nan_to_num(img, nan=0.0, posinf=1.0, neginf=0.0), 0.0, 1.0)


def halftone_image(image, n=2, matrix=None):
    """Halftone approximation: each pixel becomes an n×n cell showing round(I n²) pixels.

    Returns a bool image n times larger in x and y ((H n, W n) or (H n, W n, C)).  The mean
    of every cell is the pixel's intensity quantized to one of the n² + 1 levels.
    """
    img = _image(image)
    cells = pattern_cells(n, matrix)
    n = cells.shape[1]
    levels = np.rint(img * n * n).astype(np.int64)
    tiles = cells[levels]                      # (H, W, [C,] n, n)
    if img.ndim == 2:
        h, w = img.shape
        return tiles.transpose(0, 2, 1, 3).reshape(h * n, w * n)
    h, w, c = img.shape
    return tiles.transpose(0, 3, 1, 4, 2).reshape(h * n, w * n, c)


def ordered_dither(image, n=4, matrix="bayer", levels=2):
    """Ordered dithering with a tiled threshold matrix at the image's own resolution.

    Thresholds (rank + 1/2)/n² in (0, 1); with ``levels`` > 2 the matrix dithers between
    neighbouring output levels.  Returns floats in {0, 1/(levels-1), ..., 1}.  Over every
    n×n tile of a constant image the mean equals the input to within 1/(2 n² (levels - 1)).
    """
    img = _image(image)
    ranks = _matrix(matrix, n)
    n = ranks.shape[0]
    if isinstance(levels, bool) or not isinstance(levels, numbers.Integral) or not 2 <= levels <= 65536:
        raise ValueError("levels must be an integer in 2..65536")
    h, w = img.shape[:2]
    thresholds = (ranks + 0.5) / (n * n)
    t = np.tile(thresholds, ((h + n - 1) // n, (w + n - 1) // n))[:h, :w]
    if img.ndim == 3:
        t = t[:, :, None]
    scaled = img * (levels - 1)
    base = np.floor(scaled)
    out = base + ((scaled - base) > t)
    return np.minimum(out, levels - 1) / (levels - 1)


@njit(cache=True)
def floyd_steinberg_kernel(img, levels, serpentine):
    """Error diffusion in place over a (H, W) float image; returns the quantized image."""
    h, w = img.shape
    q = levels - 1
    for y in range(h):
        backwards = serpentine and (y % 2 == 1)
        for k in range(w):
            x = w - 1 - k if backwards else k
            old = img[y, x]
            new = np.floor(old * q + 0.5) / q
            if new < 0.0:
                new = 0.0
            elif new > 1.0:
                new = 1.0
            img[y, x] = new
            err = old - new
            ahead = x - 1 if backwards else x + 1
            behind = x + 1 if backwards else x - 1
            if 0 <= ahead < w:
                img[y, ahead] += err * (7.0 / 16.0)
            if y + 1 < h:
                if 0 <= behind < w:
                    img[y + 1, behind] += err * (3.0 / 16.0)
                img[y + 1, x] += err * (5.0 / 16.0)
                if 0 <= ahead < w:
                    img[y + 1, ahead] += err * (1.0 / 16.0)
    return img


def floyd_steinberg(image, levels=2, serpentine=False):
    """Floyd–Steinberg error diffusion to ``levels`` output levels (2: black and white).

    Returns floats in {0, 1/(levels-1), ..., 1}.  The quantization error is carried, not
    lost, so the mean intensity is preserved up to the error pushed off the image's edges.
    ``serpentine`` runs every other row right to left, which avoids directional artefacts.
    """
    img = _image(image)
    if isinstance(levels, bool) or not isinstance(levels, numbers.Integral) or not 2 <= levels <= 65536:
        raise ValueError("levels must be an integer in 2..65536")
    if img.ndim == 2:
        return floyd_steinberg_kernel(img.copy(), int(levels), bool(serpentine))
    return np.stack([floyd_steinberg_kernel(np.ascontiguousarray(img[:, :, c]), int(levels),
                                            bool(serpentine)) for c in range(img.shape[2])], axis=2)
