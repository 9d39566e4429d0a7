"""Halftoning and dithering (§5.1.2): patterns, thresholds, preserved mean intensity."""
import numpy as np
import pytest

from softgl.color import (bayer_matrix, clustered_dot_matrix, floyd_steinberg, halftone_image,
                          ordered_dither, pattern_cells)


def test_fig_5_1_five_levels_of_a_2x2_cell():
    cells = pattern_cells(2)
    assert cells.shape == (5, 2, 2)
    assert [int(c.sum()) for c in cells] == [0, 1, 2, 3, 4]
    assert np.all(cells[1:] >= cells[:-1])               # each level adds one pixel
    assert cells[2][0, 0] and cells[2][1, 1]             # two pixels on a diagonal, not a stripe


def test_bayer_and_clustered_matrices_are_rank_permutations():
    assert bayer_matrix(2).tolist() == [[0, 2], [3, 1]]
    assert bayer_matrix(4).tolist() == [[0, 8, 2, 10], [12, 4, 14, 6], [3, 11, 1, 9], [15, 7, 13, 5]]
    for m in (bayer_matrix(8), clustered_dot_matrix(5), clustered_dot_matrix(6)):
        assert sorted(m.ravel()) == list(range(m.size))
    c = clustered_dot_matrix(6)
    centre = np.hypot(*(np.argwhere(c < 4) - 2.5).T)
    assert centre.max() < 1.0                            # the first dots sit at the centre
    with pytest.raises(ValueError):
        bayer_matrix(6)


@pytest.mark.parametrize("n", [2, 3, 4])
def test_halftone_cells_keep_the_mean(n):
    rng = np.random.default_rng(n)
    img = rng.uniform(0, 1, (7, 9))
    out = halftone_image(img, n)
    assert out.shape == (7 * n, 9 * n) and out.dtype == bool
    cell_means = out.reshape(7, n, 9, n).mean(axis=(1, 3))
    assert np.all(np.abs(cell_means - img) <= 0.5 / n ** 2 + 1e-12)


@pytest.mark.parametrize("matrix", ["bayer", "clustered"])
def test_ordered_dither_keeps_the_mean_on_every_tile(matrix):
    for level in np.linspace(0, 1, 23):
        img = np.full((16, 16), level)
        out = ordered_dither(img, 4, matrix)
        assert set(np.unique(out)) <= {0.0, 1.0}
        tiles = out.reshape(4, 4, 4, 4).mean(axis=(1, 3))
        assert np.all(np.abs(tiles - level) <= 0.5 / 16 + 1e-12)
    ramp = np.tile(np.linspace(0, 1, 64), (8, 1))
    multi = ordered_dither(ramp, 4, matrix, levels=4)
    assert set(np.round(np.unique(multi) * 3, 9)) <= {0, 1, 2, 3}
    assert abs(multi.mean() - ramp.mean()) < 0.01


@pytest.mark.parametrize("serpentine", [False, True])
def test_floyd_steinberg_keeps_the_mean(serpentine):
    rng = np.random.default_rng(9)
    smooth = np.add.outer(np.linspace(0, 0.6, 48), np.linspace(0, 0.4, 64))
    for img in (smooth, rng.uniform(0, 1, (40, 50)), np.full((30, 30), 0.3)):
        out = floyd_steinberg(img, serpentine=serpentine)
        assert set(np.unique(out)) <= {0.0, 1.0}
        assert abs(out.mean() - img.mean()) < 0.01
        # local means follow the input too (error stays where it was made)
        h, w = img.shape
        blocks = lambda a: a[: h // 10 * 10, : w // 10 * 10].reshape(h // 10, 10, w // 10, 10).mean(axis=(1, 3))
        assert np.all(np.abs(blocks(out) - blocks(img)) < 0.12)


def test_colour_images_nan_and_levels():
    img = np.random.default_rng(0).uniform(0, 1, (8, 8, 3))
    assert floyd_steinberg(img, levels=3).shape == (8, 8, 3)
    assert halftone_image(img, 2).shape == (16, 16, 3)
    assert np.allclose(halftone_image(img, 2).reshape(8, 2, 8, 2, 3).mean(axis=(1, 3)),
                       np.rint(img * 4) / 4)
    weird = np.array([[np.nan, 2.0], [-1.0, 0.5]])
    out = floyd_steinberg(weird)
    assert np.all(np.isfinite(out))
    with pytest.raises(ValueError):
        ordered_dither(img, 4, "random")
    with pytest.raises(ValueError):
        floyd_steinberg(img, levels=1)
