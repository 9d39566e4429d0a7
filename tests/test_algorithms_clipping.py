"""Clipping (§3.1.4, Cohen–Sutherland, Liang–Barsky, Sutherland–Hodgman)."""
import numpy as np
import pytest

from softgl.algorithms import (clip_line_pixels, clip_polygon_to_rect, cohen_sutherland,
                               cohen_sutherland_many, liang_barsky, liang_barsky_many,
                               midpoint_line, outcode, sutherland_hodgman)

RECT = (2.0, -1.0, 9.0, 6.0)


def brute_force_interval(seg, rect, n=20001):
    """Parameter interval of the segment inside the rectangle, by dense sampling."""
    x0, y0, x1, y1 = seg
    xmin, ymin, xmax, ymax = rect
    t = np.linspace(0, 1, n)
    x = x0 + t * (x1 - x0)
    y = y0 + t * (y1 - y0)
    inside = (x >= xmin) & (x <= xmax) & (y >= ymin) & (y <= ymax)
    return (t[inside].min(), t[inside].max()) if inside.any() else None


def test_real_clippers_agree_with_sampling_and_each_other():
    rng = np.random.default_rng(11)
    segs = rng.uniform(-4, 14, (300, 4))
    for seg in segs:
        ref = brute_force_interval(seg, RECT)
        cs = cohen_sutherland(*seg, *RECT)
        lb = liang_barsky(*seg, *RECT)
        if ref is None or ref[1] - ref[0] < 1e-3:
            continue                     # grazing: sampling cannot decide
        assert cs is not None and lb is not None
        assert np.allclose(cs, lb, atol=1e-9)
        x0, y0, x1, y1 = seg
        expected = [x0 + ref[0] * (x1 - x0), y0 + ref[0] * (y1 - y0),
                    x0 + ref[1] * (x1 - x0), y0 + ref[1] * (y1 - y0)]
        assert np.allclose(lb, expected, atol=2e-3 * max(1.0, np.hypot(x1 - x0, y1 - y0)))
    # far outside: rejected by both
    assert cohen_sutherland(-5, -5, -1, 20, *RECT) is None
    assert liang_barsky(-5, -5, -1, 20, *RECT) is None


def test_batch_clippers_match_scalar_ones():
    rng = np.random.default_rng(2)
    segs = rng.uniform(-4, 14, (200, 4))
    out_cs, ok_cs = cohen_sutherland_many(segs, *RECT)
    out_lb, ok_lb = liang_barsky_many(segs, *RECT)
    for k, seg in enumerate(segs):
        r = cohen_sutherland(*seg, *RECT)
        assert ok_cs[k] == (r is not None)
        if r is not None:
            assert np.allclose(out_cs[k], r)
        r = liang_barsky(*seg, *RECT)
        assert ok_lb[k] == (r is not None)
        if r is not None:
            assert np.allclose(out_lb[k], r)


def test_outcodes_and_trace():
    assert outcode(0, 0, *RECT) == 1 and outcode(10, 7, *RECT) == 2 | 8 and outcode(5, 5, *RECT) == 0
    result, steps = cohen_sutherland(0, 0, 5, 3, *RECT, trace=True)
    assert steps["code0"][0] == 1 and steps["code1"][0] == 0 and steps["code0"][-1] == 0
    assert result[0] == 2.0
    _, (t0, t1) = liang_barsky(0, 0, 10, 0, *RECT, trace=True)
    assert (t0, t1) == (0.2, 0.9)


def test_pixel_exact_clipping_keeps_the_pattern_of_the_whole_line():
    rng = np.random.default_rng(5)
    for _ in range(600):
        x0, y0, x1, y1 = rng.integers(-30, 31, 4)
        xmin, xmax = sorted(rng.integers(-25, 26, 2))
        ymin, ymax = sorted(rng.integers(-25, 26, 2))
        full = midpoint_line(x0, y0, x1, y1)
        keep = ((full[:, 0] >= xmin) & (full[:, 0] <= xmax) & (full[:, 1] >= ymin)
                & (full[:, 1] <= ymax))
        clipped = clip_line_pixels(x0, y0, x1, y1, xmin, ymin, xmax, ymax)
        assert np.array_equal(clipped, full[keep]), (x0, y0, x1, y1, xmin, ymin, xmax, ymax)


def test_pixel_exact_clipping_starts_inside_the_window():
    # a line entering through the left edge: the walk starts at x = xmin with the pixel
    # the whole line has there (not a fresh line from the clipped endpoint)
    pixels, steps = clip_line_pixels(0, 0, 20, 7, 5, 0, 20, 20, trace=True)
    assert tuple(pixels[0]) == (5, 2) and "i_start=5" in steps.algorithm
    fresh = midpoint_line(5, 2, 20, 7)
    assert not np.array_equal(pixels, fresh)           # restarting would change the pattern


def convex_area_by_sampling(poly, rect, n=600):
    """Area of a convex CCW polygon inside a rectangle, by the midpoint rule on a grid."""
    xmin, ymin, xmax, ymax = rect
    xs = xmin + (np.arange(n) + 0.5) * (xmax - xmin) / n
    ys = ymin + (np.arange(n) + 0.5) * (ymax - ymin) / n
    X, Y = np.meshgrid(xs, ys)
    inside = np.ones_like(X, bool)
    for a, b in zip(poly, np.roll(poly, -1, axis=0)):
        inside &= (b[0] - a[0]) * (Y - a[1]) - (b[1] - a[1]) * (X - a[0]) >= 0
    return inside.mean() * (xmax - xmin) * (ymax - ymin)


def shoelace(p):
    return 0.5 * (np.dot(p[:, 0], np.roll(p[:, 1], -1)) - np.dot(np.roll(p[:, 0], -1), p[:, 1]))


def test_sutherland_hodgman_area_against_sampling():
    rng = np.random.default_rng(8)
    for _ in range(40):
        k = rng.integers(3, 9)
        ang = np.sort(rng.uniform(0, 2 * np.pi, k))
        centre = rng.uniform(0, 10, 2)
        poly = centre + rng.uniform(2, 6) * np.stack([np.cos(ang), np.sin(ang)], 1)
        out = clip_polygon_to_rect(poly, *RECT)
        area = abs(shoelace(out)) if len(out) >= 3 else 0.0
        assert area == pytest.approx(convex_area_by_sampling(poly, RECT), abs=0.05)


def test_sutherland_hodgman_inside_outside_and_trace():
    square = np.array([[3, 0], [5, 0], [5, 2], [3, 2.0]])
    assert np.allclose(clip_polygon_to_rect(square, *RECT), square)
    assert len(clip_polygon_to_rect(square + 100, *RECT)) == 0
    tri = np.array([[0, 0], [8, 0], [4, 8.0]])
    out, steps = sutherland_hodgman(tri, [[1, 1], [1, 5], [7, 5], [7, 1]], trace=True)  # CW clip ok
    assert list(steps["vertices"])[-1] == len(out)
    assert abs(shoelace(out)) == pytest.approx(convex_area_by_sampling(tri, (1, 1, 7, 5)), abs=0.05)
    with pytest.raises(ValueError):
        sutherland_hodgman(tri, [[0, 0], [4, 1], [8, 0], [4, 8]])      # not convex
    with pytest.raises(ValueError):
        sutherland_hodgman([[0, 0], [1, np.nan], [1, 1]], tri)
