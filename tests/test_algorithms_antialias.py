"""Area-sampled antialiasing (§3.3) against numerically integrated coverage."""
import numpy as np
import pytest

from softgl.algorithms import antialiased_line, area_coverage, line_rectangle


def integrate_over_rectangle(x0, y0, x1, y1, weight, nu=1200, nv=240, width=1.0):
    """∫ weight(p) over the line's rectangle, midpoint rule in the rectangle's own frame."""
    length = np.hypot(x1 - x0, y1 - y0)
    t = np.array([x1 - x0, y1 - y0]) / length
    n = np.array([-t[1], t[0]])
    u = (np.arange(nu) + 0.5) / nu * length
    v = ((np.arange(nv) + 0.5) / nv - 0.5) * width
    U, V = np.meshgrid(u, v)
    px = x0 + t[0] * U + n[0] * V
    py = y0 + t[1] * U + n[1] * V
    return weight(px, py).sum() * (length / nu) * (width / nv)


def box(px_, py_):
    return lambda x, y: ((x >= px_) & (x < px_ + 1) & (y >= py_) & (y < py_ + 1)).astype(float)


def cone(cx, cy, r=1.0):
    return lambda x, y: np.clip(1 - np.hypot(x - cx, y - cy) / r, 0, None) * 3 / (np.pi * r * r)


def gauss(cx, cy, s=0.5):
    return lambda x, y: np.exp(-((x - cx) ** 2 + (y - cy) ** 2) / (2 * s * s)) / (2 * np.pi * s * s)


LINES = [(1.3, 2.2, 9.7, 6.1), (2.0, 8.5, 10.5, 1.25), (5.5, 1.0, 5.9, 9.0), (1.0, 5.5, 10.0, 5.5)]


@pytest.mark.parametrize("line", LINES)
def test_unweighted_coverage_is_the_covered_area(line):
    img = antialiased_line(*line, 12, 11, filter="box")
    for px_, py_ in [(3, 3), (5, 4), (8, 5), (2, 2), (6, 3), (5, 5), (9, 1)]:
        ref = integrate_over_rectangle(*line, box(px_, py_), nu=3000, nv=600)
        assert img[py_, px_] == pytest.approx(ref, abs=4e-3)   # sampling error ~ 1/nu
    # the coverages of all pixels add up to the line's area (it lies inside the image)
    assert img.sum() == pytest.approx(np.hypot(line[2] - line[0], line[3] - line[1]), rel=1e-12)


@pytest.mark.parametrize("line", LINES)
@pytest.mark.parametrize("kind", ["cone", "gaussian"])
def test_weighted_coverage_is_the_filter_integral(line, kind):
    img = antialiased_line(*line, 12, 11, filter=kind)
    for px_, py_ in [(3, 3), (5, 4), (8, 5), (2, 2), (6, 3), (5, 5)]:
        c = (px_ + 0.5, py_ + 0.5)
        ref = integrate_over_rectangle(*line, cone(*c) if kind == "cone" else gauss(*c))
        assert img[py_, px_] == pytest.approx(ref, abs=1e-4)


def test_filters_are_normalised():
    big = np.array([[-50, -50], [60, -50], [60, 60], [-50, 60.0]])
    for kind in ("box", "cone", "gaussian"):
        assert np.allclose(area_coverage(big, 6, 5, filter=kind), 1.0, atol=1e-9)
    # a cone wider than a pixel still integrates to one
    assert np.allclose(area_coverage(big, 6, 5, filter="cone", radius=2.5), 1.0, atol=1e-9)


def test_weighted_sampling_prefers_area_near_the_centre():
    # Fig. 3.10: two equal areas, one at the pixel centre, one near the corner
    near = np.array([[0.4, 0.4], [0.6, 0.4], [0.6, 0.6], [0.4, 0.6]])
    far = near + 0.38
    for kind, equal in (("box", True), ("cone", False), ("gaussian", False)):
        a = area_coverage(near, 1, 1, filter=kind)[0, 0]
        b = area_coverage(far, 1, 1, filter=kind)[0, 0]
        if equal:
            assert a == pytest.approx(b) == pytest.approx(0.04)
        else:
            assert a > b > 0
    # the weighted filters reach into neighbouring pixels (overlap), the box does not
    thin = np.array([[0.1, 0.1], [0.9, 0.1], [0.9, 0.9], [0.1, 0.9]])
    assert area_coverage(thin, 3, 1, filter="box")[0, 1] == 0.0
    assert area_coverage(thin, 3, 1, filter="cone")[0, 1] > 0.0


def test_orientation_and_rectangle():
    rect = line_rectangle(0, 0, 4, 0, 2.0)
    assert np.allclose(rect, [[0, -1], [4, -1], [4, 1], [0, 1]])
    tri = np.array([[1, 1], [5, 1.5], [2, 4]])
    assert np.allclose(area_coverage(tri, 6, 5), area_coverage(tri[::-1], 6, 5))


def test_bad_input():
    with pytest.raises(ValueError):
        antialiased_line(0, 0, 5, 5, 10, 10, filter="sinc")
    with pytest.raises(ValueError):
        antialiased_line(0, 0, np.nan, 5, 10, 10)
    with pytest.raises(ValueError):
        antialiased_line(0, 0, 5, 5, 0, 10)
    assert antialiased_line(3, 3, 3, 3, 5, 5).sum() == 0.0
