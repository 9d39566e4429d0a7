"""Evaluators (§5.1): values against the Bernstein formula, the GL entry points' state and
errors (Mesa's order of checks), glEvalCoord/glEvalPoint/glEvalMesh geometry read back
through feedback mode, automatic normals, display lists and attribute stacks.  Images
against Mesa: tests/programs/core_eval_*.py via test_render_programs.py."""
from math import comb

import numpy as np
import pytest

import softgl
import softgl.GL  # noqa: F401  (the GL package first: engine modules import it)
from softgl.engine import evaluators as EV
from softgl.engine import state as S

RNG = np.random.default_rng(5)


def bernstein_curve(points, t):
    n = len(points) - 1
    return sum(comb(n, i) * t ** i * (1 - t) ** (n - i) * points[i] for i in range(n + 1))


def bernstein_surface(points, s, t):
    n, m = points.shape[0] - 1, points.shape[1] - 1
    out = 0.0
    for i in range(n + 1):
        for j in range(m + 1):
            out = out + (comb(n, i) * s ** i * (1 - s) ** (n - i) *
                         comb(m, j) * t ** j * (1 - t) ** (m - j)) * points[i, j]
    return out


# ------------------------------------------------------------------ mathematics
@pytest.mark.parametrize("order", [1, 2, 3, 4, 7, 12])
def test_de_casteljau_matches_bernstein_and_its_derivative(order):
    pts = RNG.uniform(-3, 3, (order, 3))
    t = np.linspace(0, 1, 9)
    value, deriv = EV.de_casteljau(pts, t)
    for k, tk in enumerate(t):
        np.testing.assert_allclose(value[k], bernstein_curve(pts, tk), atol=1e-12)
    # d/dt of the Bernstein form: n sum (P_i+1 - P_i) B_i^(n-1)
    if order > 1:
        diff = (order - 1) * np.diff(pts, axis=0)
        for k, tk in enumerate(t):
            np.testing.assert_allclose(deriv[k], bernstein_curve(diff, tk), atol=1e-10)
    else:
        assert not deriv.any()


def test_bernstein_basis_is_a_partition_of_unity():
    t = np.linspace(0, 1, 11)
    for n in range(8):
        np.testing.assert_allclose(sum(EV.bernstein(n, i, t) for i in range(n + 1)), 1.0)


def test_map2_values_and_partials_match_the_tensor_product():
    m = S.Map2(3, [0, 0, 0])
    m.points = RNG.uniform(-1, 1, (4, 3, 3))
    m.u1, m.u2, m.v1, m.v2 = 2.0, 4.0, -1.0, 1.0
    u = RNG.uniform(2, 4, 7)
    v = RNG.uniform(-1, 1, 7)
    val, du, dv = EV.evaluate_map2(m, u, v, derivatives=True)
    s, t = (u - 2) / 2, (v + 1) / 2
    h = 1e-6
    for k in range(7):
        np.testing.assert_allclose(val[k], bernstein_surface(m.points, s[k], t[k]), atol=1e-12)
        num_du = (bernstein_surface(m.points, s[k] + h, t[k]) -
                  bernstein_surface(m.points, s[k] - h, t[k])) / (2 * h)
        num_dv = (bernstein_surface(m.points, s[k], t[k] + h) -
                  bernstein_surface(m.points, s[k], t[k] - h)) / (2 * h)
        np.testing.assert_allclose(du[k], num_du, atol=1e-6)
        np.testing.assert_allclose(dv[k], num_dv, atol=1e-6)


def test_auto_normals_of_a_rational_surface_are_normals_of_the_projected_surface():
    m = S.Map2(4, [0, 0, 0, 1])
    m.points = np.concatenate([RNG.uniform(-1, 1, (3, 3, 3)), RNG.uniform(0.5, 2, (3, 3, 1))],
                              axis=2)
    s, t = np.array([0.3, 0.6]), np.array([0.45, 0.8])
    val, du, dv = EV.evaluate_map2(m, s, t, derivatives=True)
    normals = EV.auto_normals(val, du, dv)

    def euclid(a, b):
        p = bernstein_surface(m.points, a, b)
        return p[:3] / p[3]
    h = 1e-6
    for k in range(2):
        tu = euclid(s[k] + h, t[k]) - euclid(s[k] - h, t[k])
        tv = euclid(s[k], t[k] + h) - euclid(s[k], t[k] - h)
        expect = np.cross(tu, tv)
        expect /= np.linalg.norm(expect)
        np.testing.assert_allclose(normals[k], expect, atol=1e-6)
        assert abs(np.linalg.norm(normals[k]) - 1) < 1e-12


# ------------------------------------------------------------------ state and queries
def test_default_maps_and_grids(gl):
    assert list(gl.glGetMapiv(gl.GL_MAP1_COLOR_4, gl.GL_ORDER)) == [1]
    assert list(gl.glGetMapfv(gl.GL_MAP1_COLOR_4, gl.GL_COEFF)) == [1, 1, 1, 1]
    assert list(gl.glGetMapfv(gl.GL_MAP2_NORMAL, gl.GL_COEFF)) == [0, 0, 1]
    assert list(gl.glGetMapiv(gl.GL_MAP2_VERTEX_4, gl.GL_ORDER)) == [1, 1]
    assert list(gl.glGetMapdv(gl.GL_MAP2_VERTEX_4, gl.GL_DOMAIN)) == [0, 1, 0, 1]
    assert list(gl.glGetFloatv(gl.GL_MAP1_GRID_DOMAIN)) == [0, 1]
    assert int(gl.glGetIntegerv(gl.GL_MAP1_GRID_SEGMENTS)) == 1
    assert not gl.glIsEnabled(gl.GL_AUTO_NORMAL)
    assert not gl.glIsEnabled(gl.GL_MAP2_VERTEX_3)
    assert gl.glGetError() == 0


def test_map_forms_strides_and_coefficient_order(gl):
    pts = RNG.uniform(-1, 1, (3, 2, 3)).astype(np.float32)      # uorder 3, vorder 2, k 3
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, pts)
    short = gl.glGetMapfv(gl.GL_MAP2_VERTEX_3, gl.GL_COEFF)
    # C form with padded strides: point (i, j) at i * 10 + j * 4
    flat = np.full(40, 99.0)
    for i in range(3):
        for j in range(2):
            flat[i * 10 + j * 4:i * 10 + j * 4 + 3] = pts[i, j]
    gl.glMap2d(gl.GL_MAP2_VERTEX_3, 0, 1, 10, 3, 0, 1, 4, 2, flat)
    np.testing.assert_array_equal(gl.glGetMapfv(gl.GL_MAP2_VERTEX_3, gl.GL_COEFF), short)
    np.testing.assert_array_equal(short, pts.reshape(-1))       # u-major, as the spec orders
    assert list(gl.glGetMapiv(gl.GL_MAP2_VERTEX_3, gl.GL_ORDER)) == [3, 2]
    gl.glMap1f(gl.GL_MAP1_TEXTURE_COORD_2, -1, 3, 5, 2, [0.4, 1.6, 0, 0, 0, 2.5, -1.5])
    assert list(gl.glGetMapfv(gl.GL_MAP1_TEXTURE_COORD_2, gl.GL_COEFF)) == [
        np.float32(0.4), np.float32(1.6), 2.5, -1.5]
    assert list(gl.glGetMapiv(gl.GL_MAP1_TEXTURE_COORD_2, gl.GL_COEFF)) == [0, 2, 3, -2]
    out = np.zeros(4, np.float32)
    gl.glGetMapfv(gl.GL_MAP1_TEXTURE_COORD_2, gl.GL_DOMAIN, out)   # PyOpenGL's output array
    assert list(out[:2]) == [-1, 3]
    assert gl.glGetError() == 0


ERROR_CASES = [
    # (call, arguments, error); the PyOpenGL short forms and the C forms
    ("glMap1f", ("GL_MAP1_VERTEX_3", 1, 1, 3, 2, [0.0] * 6), "GL_INVALID_VALUE"),
    ("glMap1f", ("GL_MAP1_VERTEX_3", 0, 1, 3, 0, [0.0] * 6), "GL_INVALID_VALUE"),
    ("glMap1f", ("GL_MAP1_VERTEX_3", 0, 1, 3, 31, [0.0] * 93), "GL_INVALID_VALUE"),
    ("glMap1f", ("GL_MAP1_VERTEX_3", 0, 1, 2, 2, [0.0] * 6), "GL_INVALID_VALUE"),
    ("glMap1f", ("GL_MAP1_VERTEX_3", 0, 1, 3, 2, None), "GL_INVALID_VALUE"),
    ("glMap1f", ("GL_MAP2_VERTEX_3", 0, 1, 3, 2, [0.0] * 6), "GL_INVALID_ENUM"),
    # a domain error wins over the target (Mesa checks it first), the stride does not
    ("glMap1f", ("GL_FRONT", 1, 1, 3, 2, [0.0] * 6), "GL_INVALID_VALUE"),
    ("glMap1f", ("GL_FRONT", 0, 1, 0, 2, [0.0] * 6), "GL_INVALID_ENUM"),
    ("glMap1f", ("GL_MAP1_VERTEX_4", 0, 1, [[0.0] * 3] * 2), "GL_INVALID_VALUE"),
    ("glMap2f", ("GL_MAP2_VERTEX_3", 0, 1, 0, 0, [[[0.0] * 3] * 2] * 2), "GL_INVALID_VALUE"),
    ("glMap2f", ("GL_MAP2_VERTEX_3", 0, 1, 3, 2, 0, 1, 2, 2, [0.0] * 12), "GL_INVALID_VALUE"),
    ("glMap2f", ("GL_MAP2_VERTEX_3", 0, 1, 6, 2, 0, 1, 3, 0, [0.0] * 12), "GL_INVALID_VALUE"),
    ("glMap2f", ("GL_MAP1_COLOR_4", 0, 1, 0, 1, [[[0.0] * 4] * 2] * 2), "GL_INVALID_ENUM"),
    ("glMapGrid1f", (0, 0, 1), "GL_INVALID_VALUE"),
    ("glMapGrid2d", (3, 0, 1, -1, 0, 1), "GL_INVALID_VALUE"),
    ("glEvalMesh1", ("GL_FILL", 0, 3), "GL_INVALID_ENUM"),
    ("glEvalMesh2", ("GL_LINE_STRIP", 0, 3, 0, 3), "GL_INVALID_ENUM"),
    ("glGetMapfv", ("GL_FRONT", "GL_COEFF"), "GL_INVALID_ENUM"),
    ("glGetMapiv", ("GL_MAP1_VERTEX_3", "GL_FRONT"), "GL_INVALID_ENUM"),
]


@pytest.mark.parametrize("name, args, error", ERROR_CASES,
                         ids=["%s-%d" % (c[0], i) for i, c in enumerate(ERROR_CASES)])
def test_errors(gl, name, args, error):
    before = gl.glGetMapfv(gl.GL_MAP1_VERTEX_3, gl.GL_COEFF)
    resolved = [getattr(gl, a) if isinstance(a, str) else a for a in args]
    getattr(gl, name)(*resolved)
    assert gl.glGetError() == getattr(gl, error)
    np.testing.assert_array_equal(gl.glGetMapfv(gl.GL_MAP1_VERTEX_3, gl.GL_COEFF), before)


def test_map_on_another_texture_unit_is_an_invalid_operation(gl):
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0, 1, [[1, 2, 3], [4, 5, 6]])
    assert gl.glGetError() == gl.GL_INVALID_OPERATION
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 1, 1, [[1, 2, 3], [4, 5, 6]])
    assert gl.glGetError() == gl.GL_INVALID_VALUE                 # the domain comes first
    gl.glMapGrid1f(4, 0, 1)                                        # grids and queries are fine
    gl.glGetMapfv(gl.GL_MAP1_VERTEX_3, gl.GL_COEFF)
    assert gl.glGetError() == 0
    gl.glActiveTexture(gl.GL_TEXTURE0)
    assert list(gl.glGetMapiv(gl.GL_MAP1_VERTEX_3, gl.GL_ORDER)) == [1]


def test_commands_between_begin_and_end(gl):
    gl.glBegin(gl.GL_POINTS)
    gl.glEvalCoord1f(0.5)                  # allowed
    gl.glEvalPoint2(0, 0)                  # allowed
    gl.glEnd()
    assert gl.glGetError() == 0
    for call in (lambda: gl.glEvalMesh1(gl.GL_POINT, 0, 1),
                 lambda: gl.glMapGrid1f(3, 0, 1),
                 lambda: gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0, 1, [[0, 0, 0]])):
        gl.glBegin(gl.GL_POINTS)
        call()
        gl.glEnd()
        assert gl.glGetError() == gl.GL_INVALID_OPERATION


def test_short_control_point_array_is_a_clear_error(gl):
    with pytest.raises(ValueError, match="control points"):
        gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0, 1, 3, 4, [0.0] * 6)
    assert list(gl.glGetMapiv(gl.GL_MAP1_VERTEX_3, gl.GL_ORDER)) == [1]


# ------------------------------------------------------------------ geometry via feedback
def _feedback(gl, draw, kind=None):
    kind = gl.GL_3D_COLOR if kind is None else kind
    gl.glFeedbackBuffer(100000, kind)
    gl.glRenderMode(gl.GL_FEEDBACK)
    draw()
    return gl.glRenderMode(gl.GL_RENDER)


def _identity_view(gl, size=64):
    gl.glViewport(0, 0, size, size)
    for mode in (gl.GL_PROJECTION, gl.GL_MODELVIEW):
        gl.glMatrixMode(mode)
        gl.glLoadIdentity()


def _window(p, size=64):
    """Window coordinates of normalized device coordinates (identity matrices)."""
    return np.array([(p[0] + 1) * size / 2, (p[1] + 1) * size / 2, (p[2] + 1) / 2])


def test_eval_coord_vertices_and_colours_follow_the_maps(gl):
    _identity_view(gl)
    curve = RNG.uniform(-0.9, 0.9, (4, 3)).astype(np.float32)
    colors = RNG.uniform(0, 1, (3, 4)).astype(np.float32)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 2.0, 6.0, curve)
    gl.glMap1f(gl.GL_MAP1_COLOR_4, 2.0, 6.0, colors)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glEnable(gl.GL_MAP1_COLOR_4)
    gl.glColor4f(0.25, 0.5, 0.75, 1.0)
    params = [2.0, 3.1, 4.5, 6.0]

    def draw():
        gl.glBegin(gl.GL_POINTS)
        for u in params:
            gl.glEvalCoord1f(u)
        gl.glVertex3f(0, 0, 0)             # not evaluated: the current colour again
        gl.glEnd()
    records = _feedback(gl, draw)
    assert len(records) == 5
    for (token, vert), u in zip(records, params):
        t = (u - 2.0) / 4.0
        np.testing.assert_allclose(vert.vertex, _window(bernstein_curve(curve, t)), atol=1e-4)
        np.testing.assert_allclose(vert.color, np.clip(bernstein_curve(colors, t), 0, 1),
                                   atol=1e-6)
    np.testing.assert_allclose(records[4][1].color, [0.25, 0.5, 0.75, 1.0])
    # the evaluated values never become current (as on Mesa), nor outside glBegin/glEnd
    gl.glEvalCoord1f(3.0)
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_COLOR), [0.25, 0.5, 0.75, 1.0])
    assert gl.glGetError() == 0


def test_no_vertex_map_means_no_vertex(gl):
    _identity_view(gl)
    gl.glEnable(gl.GL_MAP1_COLOR_4)

    def draw():
        gl.glBegin(gl.GL_POINTS)
        gl.glEvalCoord1f(0.5)
        gl.glEnd()
        gl.glEvalMesh1(gl.GL_POINT, 0, 1)
    assert _feedback(gl, draw) == []


def test_vertex4_map_takes_precedence_and_divides_by_w(gl):
    _identity_view(gl)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0, 1, [[-0.5, 0, 0], [0.5, 0, 0]])
    gl.glMap1f(gl.GL_MAP1_VERTEX_4, 0, 1, [[0.2, 0.2, 0, 1], [0.8, 0.8, 0, 2]])
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glEnable(gl.GL_MAP1_VERTEX_4)
    gl.glMapGrid1f(2, 0, 1)
    rec = _feedback(gl, lambda: gl.glEvalMesh1(gl.GL_POINT, 0, 2), gl.GL_3D)
    expect = [[0.2, 0.2, 0], [0.5 / 1.5, 0.5 / 1.5, 0], [0.4, 0.4, 0]]
    for (token, vert), p in zip(rec, expect):
        np.testing.assert_allclose(vert.vertex, _window(p), atol=1e-4)


def test_eval_mesh1_and_eval_point1_use_the_grid(gl):
    _identity_view(gl)
    curve = RNG.uniform(-0.9, 0.9, (3, 3)).astype(np.float32)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0, 1, curve)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glMapGrid1f(8, 1.0, 0.0)            # a reversed grid is fine
    rec = _feedback(gl, lambda: gl.glEvalMesh1(gl.GL_LINE, 2, 5), gl.GL_3D)
    assert len(rec) == 3 and all(r[0] in (gl.GL_LINE_TOKEN, gl.GL_LINE_RESET_TOKEN) for r in rec)
    got = [rec[0][1].vertex] + [r[2].vertex for r in rec]
    for i, v in zip(range(2, 6), got):
        np.testing.assert_allclose(v, _window(bernstein_curve(curve, 1.0 - i / 8)), atol=1e-4)

    def points():
        gl.glBegin(gl.GL_POINTS)
        gl.glEvalPoint1(8)
        gl.glEnd()
    rec = _feedback(gl, points, gl.GL_3D)
    np.testing.assert_allclose(rec[0][1].vertex, _window(bernstein_curve(curve, 0.0)), atol=1e-4)


def test_eval_mesh2_modes_draw_the_grid(gl):
    _identity_view(gl)
    patch = RNG.uniform(-0.9, 0.9, (3, 4, 3)).astype(np.float32)
    patch[..., 2] = 0
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, patch)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glMapGrid2f(4, 0.0, 1.0, 3, 0.0, 1.0)
    pts = _feedback(gl, lambda: gl.glEvalMesh2(gl.GL_POINT, 1, 4, 0, 2), gl.GL_3D)
    assert len(pts) == 4 * 3
    # (i, j) order: u fastest
    for k, (token, vert) in enumerate(pts):
        i, j = 1 + k % 4, k // 4
        np.testing.assert_allclose(vert.vertex, _window(bernstein_surface(patch, i / 4, j / 3)),
                                   atol=1e-4)
    lines = _feedback(gl, lambda: gl.glEvalMesh2(gl.GL_LINE, 0, 4, 0, 3), gl.GL_3D)
    # 4 rows of 4 segments along u, 5 columns of 3 segments along v
    assert len(lines) == 4 * 4 + 5 * 3
    starts = [r[1].vertex for r in lines]
    ends = [r[2].vertex for r in lines]
    # a strip starts where the previous segment did not end: 4 + 5 strips
    assert 1 + sum(not np.allclose(s, e) for s, e in zip(starts[1:], ends[:-1])) == 4 + 5
    gl.glDisable(gl.GL_CULL_FACE)
    tris = _feedback(gl, lambda: gl.glEvalMesh2(gl.GL_FILL, 0, 4, 0, 3), gl.GL_3D)
    assert len(tris) == 2 * 4 * 3 and all(r[0] == gl.GL_POLYGON_TOKEN for r in tris)
    area = 0.0
    for r in tris:
        a, b, c = (np.array(v.vertex[:2]) for v in r[1:])
        (ux, uy), (vx, vy) = b - a, c - a
        area += 0.5 * abs(ux * vy - uy * vx)
    assert area > 0
    assert gl.glGetError() == 0


def test_auto_normal_lights_the_surface(gl):
    """A flat patch facing +z, lit from +z: full diffuse with AUTO_NORMAL, dark without
    (the current normal points away)."""
    _identity_view(gl)
    flat = np.array([[[-1, -1, 0], [-1, 1, 0]], [[1, -1, 0], [1, 1, 0]]], np.float32)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, flat)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (1, 1, 1, 1))
    gl.glNormal3f(0, 0, -1)
    gl.glMapGrid2f(2, 0, 1, 2, 0, 1)
    rec = _feedback(gl, lambda: gl.glEvalMesh2(gl.GL_FILL, 0, 2, 0, 2))
    assert all(np.allclose(v.color[:3], 0, atol=1e-6) for r in rec for v in r[1:])
    gl.glEnable(gl.GL_AUTO_NORMAL)
    rec = _feedback(gl, lambda: gl.glEvalMesh2(gl.GL_FILL, 0, 2, 0, 2))
    assert all(np.allclose(v.color[:3], 1, atol=1e-6) for r in rec for v in r[1:])
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_NORMAL), [0, 0, -1])


def test_display_list_evaluates_with_the_grid_of_its_call(gl):
    _identity_view(gl)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0, 1, [[-0.5, 0, 0], [0.5, 0, 0]])
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glMapGrid1f(2, 0, 1)
    gl.glNewList(5, gl.GL_COMPILE)
    gl.glEvalMesh1(gl.GL_POINT, 0, 2)
    gl.glMapGrid1f(6, 0, 1)                # compiled: runs when the list runs
    gl.glEndList()
    assert int(gl.glGetIntegerv(gl.GL_MAP1_GRID_SEGMENTS)) == 2
    first = [r[1].vertex[0] for r in _feedback(gl, lambda: gl.glCallList(5))]
    second = [r[1].vertex[0] for r in _feedback(gl, lambda: gl.glCallList(5))]
    # x = -0.5 + u on a 64-pixel viewport: u = i / 2, then i / 6
    np.testing.assert_allclose(first, [16, 32, 48], atol=1e-4)
    np.testing.assert_allclose(second, [16, 16 + 32 / 6, 16 + 64 / 6], atol=1e-4)
    # glEvalCoord compiled inside glBegin/glEnd is part of the recorded primitive
    gl.glNewList(6, gl.GL_COMPILE)
    gl.glBegin(gl.GL_POINTS)
    gl.glEvalCoord1f(0.25)
    gl.glEnd()
    gl.glEndList()
    rec = _feedback(gl, lambda: gl.glCallList(6), gl.GL_3D)
    np.testing.assert_allclose(rec[0][1].vertex, _window([-0.25, 0, 0]), atol=1e-4)


def test_push_attrib_eval_bit_restores_maps_grids_and_enables(gl):
    gl.glMap1f(gl.GL_MAP1_NORMAL, 0, 1, [[0, 0, 1], [1, 0, 0]])
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glPushAttrib(gl.GL_EVAL_BIT)
    gl.glMap1f(gl.GL_MAP1_NORMAL, 0, 2, [[0, 1, 0]])
    gl.glMapGrid2f(7, 0, 1, 9, 0, 1)
    gl.glDisable(gl.GL_AUTO_NORMAL)
    gl.glEnable(gl.GL_MAP2_COLOR_4)
    gl.glPopAttrib()
    assert list(gl.glGetMapiv(gl.GL_MAP1_NORMAL, gl.GL_ORDER)) == [2]
    assert list(gl.glGetIntegerv(gl.GL_MAP2_GRID_SEGMENTS)) == [1, 1]
    assert gl.glIsEnabled(gl.GL_AUTO_NORMAL) and not gl.glIsEnabled(gl.GL_MAP2_COLOR_4)


def test_hostile_values_do_not_crash(gl):
    _identity_view(gl)
    bad = np.array([[np.nan, 0, 0], [np.inf, -np.inf, 1e300], [0, 0, 0]], np.float64)
    gl.glMap1d(gl.GL_MAP1_VERTEX_3, 0, 1, bad)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glMapGrid1f(5, 0, 1)
    gl.glEvalMesh1(gl.GL_LINE, 0, 5)
    gl.glMapGrid1f(3, np.nan, 1e30)
    gl.glEvalMesh1(gl.GL_POINT, 0, 3)
    gl.glBegin(gl.GL_LINE_STRIP)
    gl.glEvalCoord1f(np.inf)
    gl.glEvalCoord1f(0.5)
    gl.glEnd()
    assert gl.glGetError() == 0


def test_errors_raise_with_error_checking(gl):
    softgl.ERROR_CHECKING = True
    from softgl.error import GLError
    with pytest.raises(GLError):
        gl.glMapGrid1f(0, 0, 1)
