"""Scanline polygon fill and triangulation (§3.4) against an independent inside test."""
import numpy as np
import pytest

from softgl.algorithms import (ear_clipping, fill_polygon, is_convex, is_monotone,
                               point_in_polygon, triangulate_monotone)


def winding_numbers(points, contours):
    """Winding number of each point by summing the signed angles the contours sweep."""
    total = np.zeros(len(points))
    for c in contours:
        d = c[None, :, :] - points[:, None, :]
        ang = np.arctan2(d[..., 1], d[..., 0])
        da = np.roll(ang, -1, axis=1) - ang
        da = (da + np.pi) % (2 * np.pi) - np.pi
        total += da.sum(axis=1)
    return np.rint(total / (2 * np.pi)).astype(int)


def centres(width, height):
    yy, xx = np.mgrid[0:height, 0:width]
    return np.stack([xx.ravel() + 0.5, yy.ravel() + 0.5], axis=1)


def oracle_mask(contours, width, height, rule):
    w = winding_numbers(centres(width, height), contours).reshape(height, width)
    return (w % 2 != 0) if rule == "evenodd" else (w != 0)


@pytest.mark.parametrize("seed", range(30))
@pytest.mark.parametrize("rule", ["evenodd", "nonzero"])
def test_fill_matches_winding_number_oracle_on_random_polygons(seed, rule):
    rng = np.random.default_rng(seed)
    n = rng.integers(3, 14)
    poly = rng.uniform(-3, 35, (n, 2))                 # arbitrary: self-intersecting, off-screen
    mask = fill_polygon(poly, 32, 28, rule)
    assert np.array_equal(mask, oracle_mask([poly], 32, 28, rule))
    assert np.array_equal(mask.ravel(), point_in_polygon(centres(32, 28), poly, rule))


@pytest.mark.parametrize("rule", ["evenodd", "nonzero"])
def test_polygons_with_holes(rule):
    rng = np.random.default_rng(3)
    for _ in range(10):
        outer = rng.uniform(2, 30, (7, 2))
        c = rng.uniform(8, 22, 2)
        ang = np.linspace(0, 2 * np.pi, 6, endpoint=False)
        hole_ccw = c + 4 * np.stack([np.cos(ang), np.sin(ang)], 1)
        for hole in (hole_ccw, hole_ccw[::-1]):
            contours = [outer, hole]
            assert np.array_equal(fill_polygon(contours, 32, 32, rule),
                                  oracle_mask(contours, 32, 32, rule))


def test_parity_and_nonzero_differ_for_a_pentagram():
    t = np.pi / 2 + np.arange(5) * 4 * np.pi / 5
    star = np.stack([16 + 12 * np.cos(t), 16 + 12 * np.sin(t)], 1)
    even = fill_polygon(star, 32, 32, "evenodd")
    nonzero = fill_polygon(star, 32, 32, "nonzero")
    assert even.sum() < nonzero.sum() and not even[16, 16] and nonzero[16, 16]
    assert np.all(nonzero[even])


def test_pixel_centre_rule_and_shared_edges():
    square = np.array([[0, 0], [4, 0], [4, 4], [0, 4.0]])
    m = fill_polygon(square, 6, 6)
    assert m.sum() == 16 and m[:4, :4].all()
    # centres exactly on edges: left/bottom edges inclusive, right/top exclusive
    m = fill_polygon([[0.5, 0.5], [2.5, 0.5], [2.5, 2.5], [0.5, 2.5]], 4, 4)
    assert m.sum() == 4 and m[0:2, 0:2].all()
    # a fan of triangles through lattice points covers every pixel exactly once
    grid = np.array([[1, 1], [9, 1], [9, 7], [5, 9], [1, 7.0]])
    count = np.zeros((10, 10), int)
    for k in range(1, len(grid) - 1):
        count += fill_polygon(grid[[0, k, k + 1]], 10, 10)
    assert np.array_equal(count > 0, fill_polygon(grid, 10, 10)) and count.max() == 1


def test_spans_trace_reproduces_the_mask():
    poly = np.array([[1, 1], [12, 3], [7, 11], [4, 6.5]])
    mask, steps = fill_polygon(poly, 14, 13, trace=True)
    redo = np.zeros_like(mask)
    for y, a, b in zip(steps["y"], steps["x_start"], steps["x_stop"]):
        redo[y, a:b] = True
    assert np.array_equal(mask, redo)


def test_convex_and_monotone():
    assert is_convex([[0, 0], [4, 0], [4, 3], [0, 3]])
    assert not is_convex([[0, 0], [4, 0], [1, 1], [0, 3]])
    # Fig. 3.11-like: monotone with respect to x but not to y
    comb = [[0, 0], [6, 0], [6, 4], [4.5, 1], [3, 4], [1.5, 1], [0, 4]]
    assert is_monotone(comb, "x") and not is_monotone(comb, "y")
    assert is_monotone([[0, 0], [4, 0], [4, 3], [0, 3]], "y")


def random_simple_polygon(rng, n):
    """Star-shaped around its centre, hence simple."""
    ang = np.sort(rng.uniform(0, 2 * np.pi, n))
    rad = rng.uniform(3, 12, n)
    return 16 + np.stack([rad * np.cos(ang), rad * np.sin(ang)], 1)


def random_monotone_polygon(rng, n):
    ys = np.sort(rng.uniform(2, 30, n))[::-1]
    left = rng.random(n) < 0.5
    left[0] = left[-1] = True
    xs = np.where(left, rng.uniform(1, 14, n), rng.uniform(18, 31, n))
    xs[0] = xs[-1] = 16.0       # top and bottom between the chains: no edges can cross
    chain_l = [(xs[i], ys[i]) for i in range(n) if left[i]]
    chain_r = [(xs[i], ys[i]) for i in range(n) if not left[i]][::-1]
    return np.array(chain_l + chain_r)                  # CCW: down the left, up the right


def check_triangulation(poly, tris):
    n = len(poly)
    assert tris.shape == (n - 2, 3)
    area = lambda p: 0.5 * abs(np.dot(p[:, 0], np.roll(p[:, 1], -1)) - np.dot(np.roll(p[:, 0], -1), p[:, 1]))
    assert sum(area(poly[t]) for t in tris) == pytest.approx(area(poly), rel=1e-9)
    count = np.zeros((32, 32), int)
    for t in tris:
        count += fill_polygon(poly[t], 32, 32)
    assert count.max() <= 1                                # no overlaps
    assert np.array_equal(count == 1, fill_polygon(poly, 32, 32))   # no gaps


@pytest.mark.parametrize("seed", range(15))
def test_ear_clipping(seed):
    rng = np.random.default_rng(seed)
    poly = random_simple_polygon(rng, int(rng.integers(3, 16)))
    check_triangulation(poly, ear_clipping(poly))
    check_triangulation(poly[::-1], ear_clipping(poly[::-1]))
    _, steps = ear_clipping(poly, trace=True)
    assert len(steps) == len(poly) - 2


@pytest.mark.parametrize("seed", range(15))
def test_monotone_triangulation(seed):
    rng = np.random.default_rng(100 + seed)
    poly = random_monotone_polygon(rng, int(rng.integers(3, 16)))
    check_triangulation(poly, triangulate_monotone(poly))
    check_triangulation(poly[::-1], triangulate_monotone(poly[::-1]))


def test_monotone_triangulation_rejects_non_monotone():
    with pytest.raises(ValueError):
        triangulate_monotone([[0, 0], [6, 0], [6, 4], [3, 1], [0, 4]][::-1] + [[-1, 2]])


def test_bad_input():
    with pytest.raises(ValueError):
        fill_polygon([[0, 0], [1, np.nan], [2, 2]], 4, 4)
    with pytest.raises(ValueError):
        fill_polygon([[0, 0], [1, 0], [1, 1]], 4, 4, rule="winding")
    with pytest.raises(ValueError):
        fill_polygon([[0, 0], [1, 0], [1, 1]], -4, 4)
    # huge coordinates: still exact; centres on the hypotenuse (a left edge) are inside
    assert fill_polygon([[0, 0], [1e8, 0], [1e8, 1e8]], 4, 4).sum() == 10
    assert fill_polygon(np.zeros((0, 2)), 3, 3).sum() == 0
