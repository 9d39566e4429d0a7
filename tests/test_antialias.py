"""Antialiasing by coverage (engine/antialias.py): the exact pixel areas against numerically
integrated coverage (supersampling), and smooth lines, points and polygons as rendered.

With additive blending (GL_SRC_ALPHA, GL_ONE) of white onto black, a pixel's value is
255 x coverage, so the image itself is the coverage map to compare.
"""
import math

import numpy as np
import pytest

from conftest import pixel_ortho
from softgl.engine import antialias as AA

N = 64
S = 96                                     # supersamples per pixel side for the oracles


def samples():
    o = (np.arange(S) + 0.5) / S
    return np.meshgrid(o, o)


SX, SY = samples()


def supersampled(inside, x0=0.0, y0=0.0):
    return inside(x0 + SX, y0 + SY).mean()


# ------------------------------------------------------------------ the area functions
def test_halfplane_area_against_supersampling():
    rng = np.random.default_rng(1)
    for _ in range(300):
        a = rng.uniform(0, 2 * math.pi)
        nx, ny = math.cos(a), math.sin(a)
        if rng.random() < 0.1:
            nx, ny = (1.0, 0.0) if rng.random() < 0.5 else (0.0, -1.0)
        d = rng.uniform(-1.6, 1.6)
        want = supersampled(lambda x, y: nx * x + ny * y <= d)
        assert abs(AA.halfplane_area(nx, ny, d) - want) < 2.5 / S


def test_clipped_square_area_against_supersampling():
    rng = np.random.default_rng(2)
    for _ in range(200):
        m = int(rng.integers(1, 5))
        planes = np.zeros((4, 3))
        for k in range(m):
            a = rng.uniform(0, 2 * math.pi)
            planes[k] = (math.cos(a), math.sin(a), rng.uniform(-0.5, 1.2))

        def inside(x, y):
            ok = np.ones_like(x, bool)
            for k in range(m):
                ok &= planes[k, 0] * x + planes[k, 1] * y <= planes[k, 2]
            return ok
        assert abs(AA.clipped_square_area(planes, m) - supersampled(inside)) < 4.0 / S


def test_disc_area_against_supersampling_and_total():
    rng = np.random.default_rng(3)
    for _ in range(300):
        R = rng.uniform(0.2, 4.0)
        x0, y0 = rng.uniform(-R - 1, R, 2)
        want = supersampled(lambda x, y: x * x + y * y <= R * R, x0, y0)
        assert abs(AA.disc_area(x0, x0 + 1, y0, y0 + 1, R) - want) < 4.0 / S
    # the pixel areas of a disc add up to pi R^2
    R, cx, cy = 2.7, 0.3, -0.45
    total = sum(AA.disc_area(i - cx, i + 1 - cx, j - cy, j + 1 - cy, R)
                for i in range(-5, 5) for j in range(-5, 5))
    assert abs(total - math.pi * R * R) < 1e-9


def line_coverage_oracle(p0, p1, width, shape):
    """Supersampled coverage of the line rectangle for every pixel of an image, the pixel
    square taken in the line's frame (turned to its direction, centred on the pixel
    centre): the box filter of §3.3.1 across and along the line, as Mesa samples."""
    h, w = shape
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    d = p1 - p0
    length = np.hypot(*d)
    u = d / length
    v = np.array([-u[1], u[0]])
    cov = np.zeros(shape)
    lo = np.floor(np.minimum(p0, p1) - width).astype(int)
    hi = np.ceil(np.maximum(p0, p1) + width).astype(int)
    for y in range(max(lo[1], 0), min(hi[1], h)):
        for x in range(max(lo[0], 0), min(hi[0], w)):
            px, py = x + 0.5 - p0[0], y + 0.5 - p0[1]
            a = px * u[0] + py * u[1] + (SX - 0.5)
            b = px * v[0] + py * v[1] + (SY - 0.5)
            cov[y, x] = ((a >= 0) & (a <= length) & (np.abs(b) <= width / 2)).mean()
    return cov


def test_line_coverage_against_supersampling():
    rng = np.random.default_rng(4)
    for _ in range(40):
        p0 = rng.uniform(2, 10, 2)
        p1 = p0 + rng.uniform(-6, 6, 2)
        width = rng.uniform(1.0, 4.0)
        d = p1 - p0
        length = float(np.hypot(*d))
        ux, uy = d / length
        vx, vy = -uy, ux
        want = line_coverage_oracle(p0, p1, width, (16, 16))
        for y in range(16):
            for x in range(16):
                U = ux * (x + 0.5 - p0[0]) + uy * (y + 0.5 - p0[1])
                V = vx * (x + 0.5 - p0[0]) + vy * (y + 0.5 - p0[1])
                got = AA.line_coverage(U, V, length, width / 2)
                assert abs(got - want[y, x]) < 4.0 / S, (p0, p1, width, x, y)


def test_line_coverage_is_mesas_ramp():
    """Mesa (llvmpipe) smooth lines, measured: coverage falls linearly over one pixel
    across, from w/2 - 1/2 to w/2 + 1/2, and likewise around each endpoint."""
    assert AA.line_coverage(5.0, 0.0, 10.0, 0.5) == 1.0
    assert AA.line_coverage(5.0, 0.75, 10.0, 0.5) == pytest.approx(0.25)
    assert AA.line_coverage(5.0, -1.0, 10.0, 0.5) == 0.0
    assert AA.line_coverage(0.0, 0.0, 10.0, 1.5) == pytest.approx(0.5)
    assert AA.line_coverage(10.2, 1.5, 10.0, 1.5) == pytest.approx(0.3 * 0.5)


# ------------------------------------------------------------------ rendered
def coverage_image(gl):
    data = gl.glReadPixels(0, 0, N, N, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(N, N, 4)[..., 0] / 255.0


def additive(gl):
    pixel_ortho(gl)
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE)
    gl.glColor4f(1, 1, 1, 1)


@pytest.mark.parametrize("p0,p1,width", [((5.2, 7.7), (58.3, 41.9), 1.0),
                                          ((40.6, 3.1), (12.4, 60.2), 2.5),
                                          ((4.0, 30.5), (60.0, 30.5), 3.0),
                                          ((31.7, 5.3), (33.1, 58.8), 5.25)])
def test_smooth_line_is_its_rectangle_area_sampled(gl, p0, p1, width):
    additive(gl)
    gl.glEnable(gl.GL_LINE_SMOOTH)
    gl.glLineWidth(width)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(*p0)
    gl.glVertex2f(*p1)
    gl.glEnd()
    got = coverage_image(gl)
    want = line_coverage_oracle(p0, p1, width, (N, N))
    assert np.abs(got - want).max() < 1.0 / 255 + 4.0 / S
    # the total is the rectangle's area
    assert abs(got.sum() - np.hypot(*np.subtract(p1, p0)) * width) < 0.01 * got.sum()


def test_smooth_line_colours_interpolate_and_alpha_takes_coverage(gl):
    pixel_ortho(gl)
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_LINE_SMOOTH)             # no blending: alpha = coverage is written
    gl.glLineWidth(2.0)
    gl.glBegin(gl.GL_LINES)
    gl.glColor4f(1, 0, 0, 1)
    gl.glVertex2f(4, 20.5)
    gl.glColor4f(0, 0, 1, 1)
    gl.glVertex2f(60, 20.5)
    gl.glEnd()
    data = gl.glReadPixels(0, 0, N, N, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    img = np.frombuffer(data, np.uint8).reshape(N, N, 4).astype(int)
    assert img[20, 4, 3] == 255 and abs(img[20, 4, 0] - 255 * (1 - 0.5 / 56)) <= 1
    assert img[21, 10, 3] == 128 and img[19, 10, 3] == 128     # half-covered rows
    t = (32.5 - 4) / 56
    assert abs(img[20, 32, 0] - 255 * (1 - t)) <= 1 and abs(img[20, 32, 2] - 255 * t) <= 1


def test_smooth_stippled_lines_leave_gaps(gl):
    additive(gl)
    gl.glEnable(gl.GL_LINE_SMOOTH)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(4, 0x00FF)                # 32 on, 32 off
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(0, 10.5)
    gl.glVertex2f(64, 10.5)
    gl.glEnd()
    row = coverage_image(gl)[10]
    assert (row[1:31] == 1).all() and (row[33:64] == 0).all()


def disc_oracle(cx, cy, R, shape):
    cov = np.zeros(shape)
    for y in range(int(cy - R) - 1, int(cy + R) + 2):
        for x in range(int(cx - R) - 1, int(cx + R) + 2):
            cov[y, x] = (((x + SX - cx) ** 2 + (y + SY - cy) ** 2) <= R * R).mean()
    return cov


@pytest.mark.parametrize("size,center", [(1.0, (20.5, 20.5)), (4.0, (30.3, 12.8)),
                                         (9.5, (40.0, 40.0)), (17.0, (20.25, 44.6))])
def test_smooth_point_nicest_is_its_disc_area_sampled(gl, size, center):
    additive(gl)
    gl.glEnable(gl.GL_POINT_SMOOTH)
    gl.glHint(gl.GL_POINT_SMOOTH_HINT, gl.GL_NICEST)
    gl.glPointSize(size)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(*center)
    gl.glEnd()
    got = coverage_image(gl)
    want = disc_oracle(*center, size / 2, (N, N))
    assert np.abs(got - want).max() < 1.0 / 255 + 4.0 / S
    assert abs(got.sum() - math.pi * size * size / 4) < 0.02 * got.sum()


@pytest.mark.parametrize("hint", ["DONT_CARE", "FASTEST"])
def test_smooth_point_default_is_round_without_coverage(gl, hint):
    """As Mesa's llvmpipe: the pixels whose centre lies in the disc of radius
    max(size / 2, 1), at full intensity."""
    additive(gl)
    gl.glEnable(gl.GL_POINT_SMOOTH)
    gl.glHint(gl.GL_POINT_SMOOTH_HINT, getattr(gl, "GL_" + hint))
    for size, (cx, cy) in ((1.0, (10.3, 10.6)), (5.0, (30.3, 12.8)), (12.0, (40.1, 40.2))):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(cx, cy)
        gl.glEnd()
        got = coverage_image(gl)
        ys, xs = np.mgrid[0:N, 0:N]
        R = max(size / 2, 1.0)
        want = ((xs + 0.5 - cx) ** 2 + (ys + 0.5 - cy) ** 2 < R * R).astype(float)
        assert (got == want).all(), size
    # on the circle the centres below and to the left belong to the point (size 1 at a
    # pixel centre is 3 pixels on llvmpipe: the centre one, the left and the lower)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glPointSize(1.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(20.5, 30.5)
    gl.glEnd()
    lit = set(zip(*np.nonzero(coverage_image(gl))))
    assert lit == {(30, 20), (30, 19), (29, 20)}


def triangle_oracle(tri, shape):
    a, b, c = [np.asarray(p, float) for p in tri]

    def inside(x, y):
        def e(p, q):
            return (q[0] - p[0]) * (y - p[1]) - (q[1] - p[1]) * (x - p[0])
        s = np.sign((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
        return (s * e(a, b) >= 0) & (s * e(b, c) >= 0) & (s * e(c, a) >= 0)
    cov = np.zeros(shape)
    for y in range(shape[0]):
        for x in range(shape[1]):
            cov[y, x] = supersampled(inside, x, y)
    return cov


def test_smooth_polygon_nicest_edge_coverage(gl):
    additive(gl)
    gl.glEnable(gl.GL_POLYGON_SMOOTH)
    gl.glHint(gl.GL_POLYGON_SMOOTH_HINT, gl.GL_NICEST)
    tri = [(5.3, 6.1), (40.7, 12.2), (18.9, 33.4)]
    gl.glBegin(gl.GL_TRIANGLES)
    for p in tri:
        gl.glVertex2f(*p)
    gl.glEnd()
    got = coverage_image(gl)[:40, :44]
    want = triangle_oracle(tri, (40, 44))
    assert np.abs(got - want).max() < 1.0 / 255 + 4.0 / S


def test_smooth_polygons_saturate_blending_closes_shared_edges(gl):
    """Front-to-back with glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE) (the spec's recipe):
    two triangles of a quad sum to full coverage along their shared diagonal."""
    pixel_ortho(gl)
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA_SATURATE, gl.GL_ONE)
    gl.glEnable(gl.GL_POLYGON_SMOOTH)
    gl.glHint(gl.GL_POLYGON_SMOOTH_HINT, gl.GL_NICEST)
    gl.glColor4f(1, 1, 1, 1)
    gl.glBegin(gl.GL_QUADS)
    for p in ((8.4, 8.2), (50.3, 11.7), (55.1, 47.6), (10.2, 52.9)):
        gl.glVertex2f(*p)
    gl.glEnd()
    got = coverage_image(gl)
    assert (got[15:45, 16:46] >= 254 / 255).all()


@pytest.mark.parametrize("hint", ["DONT_CARE", "FASTEST"])
def test_smooth_polygon_default_is_aliased_as_on_mesa(gl, hint):
    def draw(smooth):
        additive(gl)
        if smooth:
            gl.glEnable(gl.GL_POLYGON_SMOOTH)
        else:
            gl.glDisable(gl.GL_POLYGON_SMOOTH)
        gl.glHint(gl.GL_POLYGON_SMOOTH_HINT, getattr(gl, "GL_" + hint))
        gl.glBegin(gl.GL_TRIANGLES)
        for p in ((5.3, 6.1), (40.7, 12.2), (18.9, 33.4)):
            gl.glVertex2f(*p)
        gl.glEnd()
        return coverage_image(gl)
    assert (draw(True) == draw(False)).all()
