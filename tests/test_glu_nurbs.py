"""softgl.GLU NURBS: evaluated points against an independent Cox-de Boor evaluation."""
import math

import numpy as np
import pytest

import softgl.GLU as G
from softgl.GLU import _gltokens as T
from softgl.GLU._backend import RecordingGL


@pytest.fixture
def rec():
    r = RecordingGL()
    previous = G.use_gl(r)
    yield r
    G.use_gl(previous)


def cox_de_boor(knots, order, i, u):
    """Scalar recursive B-spline basis (the textbook definition, right-open spans)."""
    if order == 1:
        return 1.0 if knots[i] <= u < knots[i + 1] else 0.0
    a = b = 0.0
    if knots[i + order - 1] > knots[i]:
        a = (u - knots[i]) / (knots[i + order - 1] - knots[i]) * cox_de_boor(knots, order - 1, i, u)
    if knots[i + order] > knots[i + 1]:
        b = (knots[i + order] - u) / (knots[i + order] - knots[i + 1]) * \
            cox_de_boor(knots, order - 1, i + 1, u)
    return a + b


def reference_curve(knots, ctrl, u, rational):
    order = len(knots) - len(ctrl)
    u = min(u, knots[len(ctrl)] - 1e-12)
    w = np.array([cox_de_boor(knots, order, i, u) for i in range(len(ctrl))])
    p = w @ np.asarray(ctrl, dtype=float)
    return p[:3] / p[3] if rational else p


def vertices(calls):
    return np.array([a for n, a in calls if n == "glVertex3f"], dtype=float)


def test_cubic_curve_matches_de_boor(rec):
    knots = [0, 0, 0, 0, 1, 2, 2.5, 4, 4, 4, 4]
    rng = np.random.default_rng(1)
    ctrl = rng.normal(size=(7, 3))
    n = G.gluNewNurbsRenderer()
    G.gluNurbsProperty(n, G.GLU_SAMPLING_METHOD, G.GLU_DOMAIN_DISTANCE)
    G.gluNurbsProperty(n, G.GLU_U_STEP, 10)
    G.gluBeginCurve(n)
    G.gluNurbsCurve(n, knots, ctrl, T.GL_MAP1_VERTEX_3)
    G.gluEndCurve(n)
    calls = rec.take()
    assert calls[0] == ("glBegin", (T.GL_LINE_STRIP,)) and calls[-1] == ("glEnd", ())
    v = vertices(calls)
    assert len(v) == 41
    for k, u in enumerate(np.linspace(0, 4, 41)):
        assert np.allclose(v[k], reference_curve(knots, ctrl, u, False), atol=1e-5)
    assert np.allclose(v[0], ctrl[0], atol=1e-6) and np.allclose(v[-1], ctrl[-1], atol=1e-6)


def test_rational_quadratic_is_an_exact_circle(rec):
    s = math.sqrt(0.5)
    ctrl = [(1, 0, 0, 1), (s, s, 0, s), (0, 1, 0, 1), (-s, s, 0, s), (-1, 0, 0, 1),
            (-s, -s, 0, s), (0, -1, 0, 1), (s, -s, 0, s), (1, 0, 0, 1)]
    knots = [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4]
    n = G.gluNewNurbsRenderer()
    G.gluBeginCurve(n)
    G.gluNurbsCurve(n, knots, ctrl, T.GL_MAP1_VERTEX_4)
    G.gluEndCurve(n)
    v = vertices(rec.take())
    assert len(v) > 16
    assert np.allclose(np.linalg.norm(v[:, :2], axis=1), 1.0, atol=1e-6)


def test_bicubic_bezier_patch_and_normals(rec):
    grid = np.zeros((4, 4, 3))
    for i in range(4):
        for j in range(4):
            grid[i, j] = (i, j, 0.5 * i - 0.25 * j)          # a plane
    knots = [0, 0, 0, 0, 1, 1, 1, 1]
    n = G.gluNewNurbsRenderer()
    G.gluBeginSurface(n)
    G.gluNurbsSurface(n, knots, knots, grid, T.GL_MAP2_VERTEX_3)
    G.gluEndSurface(n)
    calls = rec.take()
    v = vertices(calls)
    assert np.allclose(v[:, 2], 0.5 * v[:, 0] - 0.25 * v[:, 1], atol=1e-5)
    normals = np.array([a for name, a in calls if name == "glNormal3f"])
    expect = np.array([-0.5, 0.25, 1.0]) / np.linalg.norm([-0.5, 0.25, 1.0])
    assert np.allclose(normals, expect, atol=1e-4)
    assert {a[0] for name, a in calls if name == "glBegin"} == {T.GL_QUAD_STRIP}


def test_trimmed_surface_keeps_inside_of_ccw_trim(rec):
    grid = np.array([[(i, j, 0.0) for j in range(2)] for i in range(2)])
    knots = [0, 0, 1, 1]
    n = G.gluNewNurbsRenderer()
    G.gluNurbsProperty(n, G.GLU_SAMPLING_METHOD, G.GLU_DOMAIN_DISTANCE)
    G.gluNurbsProperty(n, G.GLU_U_STEP, 8)
    G.gluNurbsProperty(n, G.GLU_V_STEP, 8)
    G.gluBeginSurface(n)
    G.gluNurbsSurface(n, knots, knots, grid, T.GL_MAP2_VERTEX_3)
    G.gluBeginTrim(n)
    G.gluPwlCurve(n, [(0.2, 0.2), (0.8, 0.2), (0.5, 0.8), (0.2, 0.2)], G.GLU_MAP1_TRIM_2)
    G.gluEndTrim(n)
    G.gluEndSurface(n)
    v = vertices(rec.take()).reshape(-1, 3, 3)
    area = sum(abs(np.cross(t[1] - t[0], t[2] - t[0])[2]) / 2 for t in v)
    assert math.isclose(area, 0.5 * 0.6 * 0.6, rel_tol=1e-6)      # the triangle's area


def test_tessellator_mode_callbacks_and_errors(rec):
    n = G.gluNewNurbsRenderer()
    got = []
    G.gluNurbsProperty(n, G.GLU_NURBS_MODE, G.GLU_NURBS_TESSELLATOR)
    G.gluNurbsCallback(n, G.GLU_NURBS_BEGIN, lambda m: got.append(("begin", m)))
    G.gluNurbsCallback(n, G.GLU_NURBS_VERTEX, lambda v: got.append(("v", tuple(v))))
    G.gluNurbsCallback(n, G.GLU_NURBS_END, lambda: got.append(("end",)))
    errors = []
    G.gluNurbsCallback(n, G.GLU_NURBS_ERROR, errors.append)
    G.gluBeginCurve(n)
    G.gluNurbsCurve(n, [0, 0, 1, 1], [(0, 0, 0), (1, 1, 1)], T.GL_MAP1_VERTEX_3)
    G.gluEndCurve(n)
    assert rec.take() == []
    assert got[0] == ("begin", T.GL_LINE_STRIP) and got[-1] == ("end",)
    assert got[1] == ("v", (0.0, 0.0, 0.0)) and got[-2] == ("v", (1.0, 1.0, 1.0))
    G.gluBeginCurve(n)
    G.gluNurbsCurve(n, [0, 1, 0.5, 1], [(0, 0, 0), (1, 1, 1)], T.GL_MAP1_VERTEX_3)   # decreasing
    G.gluEndCurve(n)
    G.gluNurbsProperty(n, G.GLU_SAMPLING_TOLERANCE, -1)
    assert errors == [G.GLU_NURBS_ERROR2, G.GLU_INVALID_VALUE]
    assert G.gluGetNurbsProperty(n, G.GLU_SAMPLING_TOLERANCE) == 50.0
