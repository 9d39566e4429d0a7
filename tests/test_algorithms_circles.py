"""Midpoint circle and ellipse (§3.2, Aufgabe 3.1)."""
import math

import numpy as np
import pytest

from softgl.algorithms import circle_octant, midpoint_circle, midpoint_ellipse

RADII = list(range(0, 41)) + [57, 100, 233]


def octant_oracle(r):
    """Column by column: y is the row whose lower midpoint (x, y - 1/2) is inside the circle and
    whose upper midpoint is outside -- (2y - 1)^2 < 4 (R^2 - x^2) < (2y + 1)^2, integers only."""
    pts = []
    x = 0
    while True:
        rhs = 4 * (r * r - x * x)
        y = (math.isqrt(rhs) + 1) // 2 if rhs > 0 else 0
        while (2 * y - 1) ** 2 >= rhs and y > 0:
            y -= 1
        while (2 * y + 1) ** 2 < rhs:
            y += 1
        if y < x:
            break
        pts.append((x, y))
        if y == x:
            break
        x += 1
    return pts


@pytest.mark.parametrize("r", RADII)
def test_circle_pixels_within_half_a_pixel_and_eightfold_symmetric(r):
    pixels = midpoint_circle(r)
    dist = np.hypot(pixels[:, 0], pixels[:, 1])
    assert np.all(np.abs(dist - r) <= 0.5)
    s = {tuple(p) for p in pixels}
    assert len(s) == len(pixels)                               # no pixel twice
    for x, y in s:
        assert {(y, x), (-x, y), (x, -y), (-x, -y), (y, -x), (-y, x), (-y, -x)} <= s
    if r > 0:                                                  # a closed 8-connected curve
        steps = np.abs(np.diff(np.vstack([pixels, pixels[:1]]), axis=0))
        assert np.all(steps.max(axis=1) == 1)


@pytest.mark.parametrize("r", RADII)
def test_integer_and_float_forms_are_identical(r):
    assert np.array_equal(midpoint_circle(r), midpoint_circle(r, integer=True))


@pytest.mark.parametrize("r", RADII)
def test_octant_matches_the_midpoint_criterion(r):
    octant = [tuple(p) for p in circle_octant(r)]
    oracle = octant_oracle(r)
    # the walk stops once x >= y: the oracle's columns up to there
    assert octant[: len(oracle)] == oracle[: len(octant)]
    assert octant[0] == (0, r)


def test_trace_starts_with_the_notes_initial_values():
    _, fsteps = circle_octant(10, trace=True)
    _, isteps = circle_octant(10, integer=True, trace=True)
    assert fsteps["d"][0] == pytest.approx(5 / 4 - 10)
    assert isteps["d"][0] == 1 - 10
    assert np.allclose(fsteps["d"], isteps["d"] + 0.25)       # float d = integer d + 1/4
    assert list(fsteps["move"]) == list(isteps["move"])


def test_circle_starts_at_twelve_oclock_and_runs_clockwise():
    pixels = midpoint_circle(8)
    assert tuple(pixels[0]) == (0, 8)
    assert pixels[1][0] > 0                                   # clockwise: x grows first


@pytest.mark.parametrize("a,b", [(1, 1), (6, 3), (3, 6), (20, 7), (7, 20), (13, 13), (40, 1), (0, 5), (5, 0)])
def test_ellipse_pixels_are_nearest_to_the_curve(a, b):
    pixels = midpoint_ellipse(a, b)
    s = {tuple(p) for p in pixels}
    assert len(s) == len(pixels)
    for x, y in s:
        assert {(-x, y), (x, -y), (-x, -y)} <= s
    q = pixels[(pixels[:, 0] >= 0) & (pixels[:, 1] >= 0)]
    for x, y in q:
        # where the curve is flat (|slope| < 1) the pixel is the row nearest the curve at x,
        # where it is steep the column nearest at y; one of the two must hold within 1/2
        fy = b * math.sqrt(max(0.0, 1 - (x / a) ** 2)) if a else 0.0
        fx = a * math.sqrt(max(0.0, 1 - (y / b) ** 2)) if b else 0.0
        assert min(abs(y - fy), abs(x - fx)) <= 0.5 + 1e-9
    if a and b:
        steps = np.abs(np.diff(np.vstack([pixels, pixels[:1]]), axis=0))
        assert np.all(steps.max(axis=1) == 1)


def test_ellipse_trace_has_both_regions():
    _, steps = midpoint_ellipse(20, 7, trace=True)
    assert set(steps["region"]) == {1, 2}
    assert steps["d"][0] == 4 * 7 ** 2 - 4 * 20 ** 2 * 7 + 20 ** 2     # 4 F(1, b - 1/2)


@pytest.mark.parametrize("bad", [-1, 2.5, float("nan"), 10**9])
def test_bad_radius_is_rejected(bad):
    with pytest.raises(ValueError):
        midpoint_circle(bad)
