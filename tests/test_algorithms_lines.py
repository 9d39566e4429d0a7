"""Midpoint and double-step lines (§3.1): checked against the ideal line, not against themselves."""
import math

import numpy as np
import pytest

from softgl.algorithms import (double_step_line, line_density, midpoint_line,
                               slope_compensated_intensity)


def random_segments(n=300, seed=1, span=40):
    rng = np.random.default_rng(seed)
    segs = rng.integers(-span, span + 1, (n, 4)).tolist()
    # axis-parallel, diagonal, tie-heavy (slope 1/2) and degenerate segments in every direction
    segs += [[0, 0, 7, 0], [0, 0, -7, 0], [0, 0, 0, 7], [0, 0, 0, -7], [0, 0, 6, 6],
             [0, 0, -6, 6], [0, 0, 6, -6], [0, 0, -6, -6], [0, 0, 8, 4], [8, 4, 0, 0],
             [0, 0, 4, 8], [0, 0, -8, 4], [3, 3, 3, 3], [0, 0, 10, 1], [0, 0, 1, 10]]
    return segs


def check_line(pixels, x0, y0, x1, y1):
    dx, dy = x1 - x0, y1 - y0
    n = max(abs(dx), abs(dy)) + 1
    assert pixels.shape == (n, 2) and pixels.dtype == np.int64
    assert tuple(pixels[0]) == (x0, y0) and tuple(pixels[-1]) == (x1, y1)
    if n == 1:
        return
    x_major = abs(dx) >= abs(dy)
    major = pixels[:, 0] if x_major else pixels[:, 1]
    minor = pixels[:, 1] if x_major else pixels[:, 0]
    start, step = (x0, np.sign(dx)) if x_major else (y0, np.sign(dy))
    # exactly one pixel per major-axis step
    assert np.array_equal(major, start + step * np.arange(n))
    # within half a pixel of the ideal line along the minor axis
    if x_major:
        ideal = y0 + dy * (pixels[:, 0] - x0) / dx
    else:
        ideal = x0 + dx * (pixels[:, 1] - y0) / dy
    assert np.all(np.abs(minor - ideal) <= 0.5 + 1e-12)
    # 8-connected
    assert np.all(np.abs(np.diff(pixels, axis=0)) <= 1)


@pytest.mark.parametrize("seg", random_segments())
def test_midpoint_line_matches_the_ideal_line(seg):
    check_line(midpoint_line(*seg), *seg)


def test_both_directions_of_travel_give_the_same_pixels():
    for x0, y0, x1, y1 in random_segments(400, seed=7):
        fwd = {tuple(p) for p in midpoint_line(x0, y0, x1, y1)}
        back = midpoint_line(x1, y1, x0, y0)
        assert fwd == {tuple(p) for p in back}
        assert tuple(back[0]) == (x1, y1)


def test_ties_follow_the_course_convention():
    # slope 1/2 passes exactly through the midpoint at x = 1: left to right chooses E
    assert midpoint_line(0, 0, 2, 1).tolist() == [[0, 0], [1, 0], [2, 1]]
    # right to left chooses SW at the same midpoint, giving the same pixel (1, 0)
    assert midpoint_line(2, 1, 0, 0).tolist() == [[2, 1], [1, 0], [0, 0]]


def test_trace_reports_the_decision_variable_of_the_notes():
    x0, y0, x1, y1 = 2, 1, 13, 6
    pixels, steps = midpoint_line(x0, y0, x1, y1, trace=True)
    dx, dy = x1 - x0, y1 - y0
    assert len(steps) == len(pixels) - 1
    assert steps["d"][0] == 2 * dy - dx                      # d_ini = 2 dy - dx
    # d = 2 F(M) with F(x, y) = dy (x - x0) - dx (y - y0), M = (x_p + 1, y_p + 1/2)
    xp, yp = pixels[:-1, 0], pixels[:-1, 1]
    expected = 2 * (dy * (xp + 1 - x0)) - dx * (2 * (yp - y0) + 1)
    assert np.array_equal(steps["d"], expected)
    assert np.array_equal(steps["move"] == "NE", steps["d"] > 0)
    assert "NE" in steps.table()


@pytest.mark.parametrize("seg", random_segments(150, seed=3))
def test_double_step_gives_the_midpoint_pixels(seg):
    assert np.array_equal(double_step_line(*seg), midpoint_line(*seg))


def test_double_step_decides_two_pixels_per_test():
    pixels, steps = double_step_line(0, 0, 20, 7, trace=True)
    assert len(steps) == 10
    assert set(steps["pattern"]) <= {1, 2, 3}          # slope < 1/2: no pattern 4
    _, steep = double_step_line(0, 0, 20, 15, trace=True)
    assert set(steep["pattern"]) <= {2, 3, 4}          # slope > 1/2: no pattern 1
    _, odd = double_step_line(0, 0, 7, 2, trace=True)
    assert odd["pattern"][-1] == 0                     # final single step


def test_double_step_half_intensity_variant():
    for seg in random_segments(100, seed=5):
        x0, y0, x1, y1 = seg
        pixels, intensity = double_step_line(*seg, antialias=True)
        assert set(np.unique(intensity)) <= {0.5, 1.0}
        x_major = abs(x1 - x0) >= abs(y1 - y0)
        major = pixels[:, 0] if x_major else pixels[:, 1]
        # every major position gets total intensity 1 ...
        for m in np.unique(major):
            assert intensity[major == m].sum() == 1.0
        # ... and the half-intensity pixels are the two candidates around the ideal line
        exact = midpoint_line(*seg)
        for (x, y), w in zip(pixels, intensity):
            if w == 1.0:
                assert [x, y] in exact.tolist()
            else:
                dist = (abs(y - (y0 + (y1 - y0) * (x - x0) / (x1 - x0))) if x_major
                        else abs(x - (x0 + (x1 - x0) * (y - y0) / (y1 - y0))))
                assert dist < 1.0


def test_intensity_varies_with_slope():
    assert line_density(1, 0) == 1.0 and line_density(0, 5) == 1.0
    assert math.isclose(line_density(3, 3), 1 / math.sqrt(2))
    dirs = np.array([[1, 0], [5, 1], [4, 3], [1, 1], [1, 7]])
    brightness = line_density(dirs[:, 0], dirs[:, 1]) * slope_compensated_intensity(dirs[:, 0], dirs[:, 1])
    assert np.allclose(brightness, brightness[0])
    assert math.isclose(float(slope_compensated_intensity(1, 1)), 1.0)


@pytest.mark.parametrize("bad", [(0, 0, float("nan"), 1), (0, 0, 1.5, 2), (0, 0, float("inf"), 0),
                                 (0, 0, 10**12, 0), (0, 0, "3", 1), (True, 0, 1, 1)])
def test_bad_endpoints_are_rejected(bad):
    with pytest.raises((ValueError, TypeError)):
        midpoint_line(*bad)


def test_integral_floats_and_numpy_ints_are_accepted():
    assert midpoint_line(0.0, 0, np.int32(3), np.int64(1)).tolist() == [[0, 0], [1, 0], [2, 1], [3, 1]]
